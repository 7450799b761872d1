// SPDX-License-Identifier: GPL-3.0-or-later
// writeFileAtomically: the exact bytes on success, an existing file replaced whole, and on failure the step
// that failed with no temporary file left behind.
#include "io/atomic_file_write.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "io_test_support.h"

namespace pdm {
namespace {

namespace fs = std::filesystem;

class AtomicFileWrite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pdm_atomic_write_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  [[nodiscard]] long entries() const { return std::distance(fs::directory_iterator(dir_), {}); }
  fs::path dir_;
};

TEST_F(AtomicFileWrite, ReplacesAnExistingFileWithExactlyTheNewBytes) {
  const auto path = dir_ / "out.txt";
  ASSERT_FALSE(writeFileAtomically("old text that is longer\n", path));
  const std::string text("new\r\n\0binary", 12);
  ASSERT_FALSE(writeFileAtomically(text, path));
  EXPECT_EQ(test::fileText(path), text);
  EXPECT_EQ(entries(), 1) << "no temporary file left";
}

TEST_F(AtomicFileWrite, AMissingDirectoryFailsAtCreateAndLeavesNothing) {
  const auto failure = writeFileAtomically("x", dir_ / "missing" / "out.txt");
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->step, AtomicWriteFailure::Step::Create);
  EXPECT_EQ(failure->message.rfind("cannot create ", 0), 0u) << failure->message;
  EXPECT_EQ(entries(), 0);
}

TEST_F(AtomicFileWrite, ATargetThatIsADirectoryFailsAtReplaceAndKeepsIt) {
  fs::create_directories(dir_ / "taken" / "child");
  const auto failure = writeFileAtomically("x", dir_ / "taken");
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->step, AtomicWriteFailure::Step::Replace);
  EXPECT_EQ(failure->message.rfind("cannot replace ", 0), 0u) << failure->message;
  EXPECT_TRUE(fs::is_directory(dir_ / "taken" / "child"));
  EXPECT_EQ(entries(), 1) << "the temporary file is removed";
}

}  // namespace
}  // namespace pdm
