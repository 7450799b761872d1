// SPDX-License-Identifier: GPL-3.0-or-later
// `pdm plan --json` says what ended the search (`termination`, docs/api.md): the proof, the planner's own
// end, or which stop condition; a budget that is no positive number is refused in plain words.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_pdm.h"

namespace pdm::test {
namespace {

nlohmann::json plan(const std::string& scenario, const std::string& args) {
  const PdmRun r =
      runPdm("plan \"" + std::string(PDM_SOURCE_DIR) + "/scenarios/" + scenario + "\" " + args + " --json");
  return nlohmann::json::parse(r.out);
}

TEST(PlanCli, TerminationSaysWhatEndedTheSearch) {
  EXPECT_EQ(plan("paper-10wp.json", "")["termination"], "optimal");
  EXPECT_EQ(plan("paper-10wp.json", "--planner bt")["termination"], "exhausted");
  const nlohmann::json calls = plan("random-15wp-s1.json", "--max-calls 3");
  EXPECT_EQ(calls["status"], "stopped");
  EXPECT_EQ(calls["termination"], "calls");
  EXPECT_EQ(plan("random-15wp-s1.json", "--max-legs 3")["termination"], "legs");
  EXPECT_EQ(plan("random-15wp-s1.json", "--time-limit 1e-9")["termination"], "time");
}

// --threads runs alns's walkers on one or two threads (its own threads parameter); a budget of legs cuts
// the search at the same point either way, so the route and every count are the same.
TEST(PlanCli, ALegBudgetCutsAlnsAtTheSamePointOnOneAndTwoThreads) {
  const std::string args = "--planner alns --max-legs 1500 --threads ";
  const nlohmann::json one = plan("preflight-15wp-s1.json", args + "1");
  const nlohmann::json two = plan("preflight-15wp-s1.json", args + "2");
  EXPECT_EQ(one["termination"], "legs");
  EXPECT_EQ(one["route"], two["route"]);
  EXPECT_EQ(one["calls"], two["calls"]);
  EXPECT_EQ(one["legs"], two["legs"]);
  EXPECT_EQ(one["integrator_steps"], two["integrator_steps"]);
}

// A budget that is no positive number is bad input, said in a line a user can read (CLI11's own check
// printed its range up to the largest double, 300 digits).
TEST(PlanCli, ABudgetThatIsNoPositiveNumberIsRefusedInPlainWords) {
  const std::string scenario = "\"" + std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp.json\" ";
  for (const char* bad : {"--time-limit 0", "--max-legs -3", "--max-calls abc", "--time-limit 1e999"}) {
    SCOPED_TRACE(bad);
    const PdmRun r = runPdm("plan " + scenario + bad);
    EXPECT_EQ(r.exit_code, 2);
    const std::string flag = std::string(bad).substr(0, std::string(bad).find(' '));
    EXPECT_NE(r.err.find(flag + ": must be a positive number, got "), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 200u) << r.err;
  }
}

}  // namespace
}  // namespace pdm::test
