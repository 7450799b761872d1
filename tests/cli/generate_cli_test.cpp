// SPDX-License-Identifier: GPL-3.0-or-later
// `pdm generate` end to end: a valid, reproducible file on success; exit 2 on bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_temp_dir.h"
#include "run_pdm.h"

namespace pdm {
namespace {

using test::CliTempDir;
using test::readWholeFile;
using test::runPdm;

}  // namespace

TEST(GenerateCli, WritesAValidScenarioAndTheSameFileForTheSameSeed) {
  CliTempDir dir("generate");
  const auto a = dir / "a.json", b = dir / "b.json";
  const auto r = runPdm("generate --waypoints 12 --seed 5 -o \"" + a.string() + "\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(runPdm("generate --waypoints 12 --seed 5 -o \"" + b.string() + "\"").exit_code, 0);
  EXPECT_EQ(readWholeFile(a), readWholeFile(b));
  const auto v = runPdm("validate \"" + a.string() + "\"");
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.out.find("valid (12 waypoints, vehicle edge540)"), std::string::npos) << v.out;
  EXPECT_NE(readWholeFile(a).find("pdm generate --waypoints 12 --seed 5"), std::string::npos);
  ASSERT_EQ(runPdm("generate --waypoints 12 --seed 6 -o \"" + b.string() + "\"").exit_code, 0);
  EXPECT_NE(readWholeFile(a), readWholeFile(b));
}

TEST(GenerateCli, BadInputExitsTwoAndWritesNothing) {
  CliTempDir dir("generate_bad");
  const auto out = dir / "bad.json";
  for (const char* args : {"--waypoints 1 --seed 1", "--waypoints 201 --seed 1", "--waypoints x --seed 1",
                           "--waypoints 10 --seed -3", "--waypoints 10 --seed 1.5", "--seed 1"}) {
    const auto r = runPdm(std::string("generate ") + args + " -o \"" + out.string() + "\"");
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
  const auto r = runPdm("generate --waypoints 10 --seed 1 -o /nonexistent-dir/x.json");
  EXPECT_EQ(r.exit_code, 2);
  for (const char* extent : {"0", "-5", "200000", "wide"}) {
    const auto e = runPdm(std::string("generate --waypoints 10 --seed 1 --extent ") + extent + " -o \"" +
                          out.string() + "\"");
    EXPECT_EQ(e.exit_code, 2) << extent;
    EXPECT_FALSE(std::filesystem::exists(out)) << extent;
  }
}

TEST(GenerateCli, HealthyWritesAScenarioWithoutAFaultThatPlansFromTakeOff) {
  CliTempDir dir("generate_healthy");
  const auto a = dir / "h.json";
  const auto r = runPdm("generate --waypoints 6 --seed 2 --healthy --extent 4000 -o \"" + a.string() + "\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = readWholeFile(a);
  EXPECT_EQ(text.find("motor_failure"), std::string::npos);
  EXPECT_NE(text.find("--extent 4000 --healthy"), std::string::npos);
  // Planned before take-off: every waypoint but home is a candidate, so the initial route is one answer.
  const auto plan = runPdm("plan \"" + a.string() + "\" --planner exact --json");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_NE(plan.out.find("\"status\": \"optimal\""), std::string::npos) << plan.out;
}

}  // namespace pdm
