// SPDX-License-Identifier: GPL-3.0-or-later
// `pdm plan --json` says what ended the search (`termination`, docs/api.md): the proof, the planner's own
// end, or which stop condition.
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

}  // namespace
}  // namespace pdm::test
