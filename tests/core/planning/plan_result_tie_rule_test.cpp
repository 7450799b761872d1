// SPDX-License-Identifier: GPL-3.0-or-later
// PlanResult::tie_rule says how #1 won a tie of reward, so that the station can say it (its candidate list's
// tool tips): the paper's planners `bt` and `pf` keep the first route found, every other planner of the
// registry breaks ties by failures, then margin. A call budget keeps each run short.
#include <gtest/gtest.h>

#include "mission/replanning_problem.h"
#include "planning/planner_registry.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

TEST(PlanResult, SaysWhichTieRuleChoseTheBestRoute) {
  const auto problem = buildReplanningProblem(test::bundledScenario("paper-07wp"));
  const PlannerRegistry registry = makePlannerRegistry();
  ASSERT_GE(registry.planners().size(), 6u);
  for (const PlannerInfo& info : registry.planners()) {
    auto planner = registry.create(info.name, registry.paramsFor(info.name));
    const PlanResult r = planner->solve(problem, StopCondition::maxCalls(300), nullptr);
    const bool paper = info.name == "bt" || info.name == "pf";
    EXPECT_EQ(r.tie_rule, paper ? TieRule::FirstFound : TieRule::Margin) << info.name;
  }
}

}  // namespace
}  // namespace pdm
