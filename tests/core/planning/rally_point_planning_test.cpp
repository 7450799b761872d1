// SPDX-License-Identifier: GPL-3.0-or-later
// Rally points as ends of routes (docs/formats.md, "Geofences and rally points"): the severe fault of issue
// 20 (paper-10 with motor 2 at efficiency 0.05) has no route home, but a field 600 m from the fault point
// saves the aircraft; home's reward is earned only at home, so with home in reach the planners trade the
// two off with no knob; a rally point in the middle of a route is not a route.
#include <gtest/gtest.h>

#include <cmath>

#include "expect_flies.h"
#include "mission/replanning_problem.h"
#include "mission/route_evaluator.h"
#include "planning/backtracking_planner.h"
#include "planning/exact_planner.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

Scenario severeFault() {
  Scenario s = test::bundledScenario("paper-10wp");
  s.faults[0].efficiency = 0.05;
  return s;
}

// A field 600 m from the fault point, toward home, on the ground (z 0).
RallyPoint fieldNear(const ReplanningProblem& p) {
  const double d = std::hypot(p.start.x_m, p.start.y_m);
  return {101, "Field B", p.start.x_m * (1.0 - 600.0 / d), p.start.y_m * (1.0 - 600.0 / d), 0.0};
}

TEST(RallyPointPlanning, TheSevereFaultHasNoRouteHomeButLandsAtAFieldNearby) {
  const auto without = buildReplanningProblem(severeFault());
  EXPECT_FALSE(ExactPlanner().solve(without, {}, nullptr).has_solution);
  Scenario s = severeFault();
  s.rally_points.push_back(fieldNear(*without));
  const auto with = buildReplanningProblem(s);
  EXPECT_EQ(with->terminals, (std::vector<int>{1, 101}));
  const PlanResult r = ExactPlanner().solve(with, {}, nullptr);
  ASSERT_TRUE(r.has_solution);
  EXPECT_EQ(r.status, PlanStatus::Optimal);
  EXPECT_EQ(r.best_route.back(), 101);
  test::expectFlies(with, r);
  // Home's reward (41) is forfeited: only waypoint 2, reached before the fault, counts.
  EXPECT_DOUBLE_EQ(r.best_reward, 52.0);
  const PlanResult bt =
      BacktrackingPlanner(BacktrackingPlanner::Pruning::OnPrefixFailure).solve(with, {}, nullptr);
  EXPECT_EQ(bt.best_route, r.best_route);
}

TEST(RallyPointPlanning, WithHomeInReachTheRewardDecidesWhereTheRouteEnds) {
  // The paper's fault: home is reachable with 4, 8, 9, 7 (377). A rally point beside the last waypoint
  // saves the flight home but forfeits home's 41: the optimum still ends at home unless the saving buys
  // more than 41 of reward.
  Scenario s = test::bundledScenario("paper-10wp");
  const auto base = buildReplanningProblem(s);
  const PlanResult home_only = ExactPlanner().solve(base, {}, nullptr);
  ASSERT_TRUE(home_only.has_solution);
  s.rally_points.push_back({101, "", 1300, 6300, 0});  // beside waypoint 9, far from home
  const auto with = buildReplanningProblem(s);
  const PlanResult r = ExactPlanner().solve(with, {}, nullptr);
  ASSERT_TRUE(r.has_solution);
  test::expectFlies(with, r);
  EXPECT_GE(r.best_reward, home_only.best_reward) << "more ends never lower the best reward";
  RouteEvaluator ev(with);
  std::vector<int> to_rally(home_only.best_route.begin(), home_only.best_route.end() - 1);
  to_rally.push_back(101);
  const Evaluation e = ev.evaluate(to_rally);
  if (e.feasible) {
    EXPECT_DOUBLE_EQ(e.reward, home_only.best_reward - 41.0);
  }
}

TEST(RallyPointPlanning, ARallyPointCannotBeFlownThrough) {
  Scenario s = test::bundledScenario("paper-10wp");
  s.rally_points.push_back({101, "", 2000, 2000, 0});
  const auto p = buildReplanningProblem(s);
  RouteEvaluator ev(p);
  EXPECT_EQ(ev.evaluate({101, 4, 1}).failure, FailureReason::NotHome);
  EXPECT_TRUE(ev.evaluate({4, 101}).feasible || ev.evaluate({4, 101}).failure != FailureReason::NotHome);
}

}  // namespace
}  // namespace pdm
