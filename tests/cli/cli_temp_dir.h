// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A fresh directory under the system temp directory for one end-to-end test, removed with everything in it
// when the test ends; `quoted(name)` gives a shell-quoted path inside it for runPdm command lines.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

namespace pdm::test {

class CliTempDir {
 public:
  explicit CliTempDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("pdm_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~CliTempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  CliTempDir(const CliTempDir&) = delete;
  CliTempDir& operator=(const CliTempDir&) = delete;

  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  [[nodiscard]] std::string quoted(const std::string& name) const {
    return "\"" + (path_ / name).string() + "\"";
  }

 private:
  std::filesystem::path path_;
};

}  // namespace pdm::test
