// SPDX-License-Identifier: GPL-3.0-or-later
// `pdm --version` end to end (docs/formats.md#command-line): "pdm VERSION" on one line of stdout, exit 0, where
// VERSION is the CMake project version, plus "(git DESCRIBE)" in a checkout build.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "pdm_version.h"
#include "run_pdm.h"

namespace pdm {
namespace {

using test::runPdm;

TEST(VersionCli, PrintsNameAndVersionOnOneLineAndExitsZero) {
  const auto r = runPdm("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("pdm ") + PDM_VERSION_STRING + "\n");
  EXPECT_TRUE(std::regex_match(r.out, std::regex(R"(pdm \d+\.\d+\.\d+( \(git [^\n()]+\))?\n)"))) << r.out;
  EXPECT_EQ(r.err, "");
}

TEST(VersionCli, VersionWinsOverTheMissingSubcommand) {
  // --version needs no subcommand; without one and without --version it is still bad usage.
  EXPECT_EQ(runPdm("--version").exit_code, 0);
  const auto r = runPdm("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("subcommand"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pdm
