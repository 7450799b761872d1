// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/backtracking_planner.h"

#include <gtest/gtest.h>

#include "planning/planner_registry.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

// Home, two waypoints close by and one far beyond the battery's reach; no fault, so the whole mission is
// planned from take-off. Nodes of BT by hand: [] ; [2] [3] [4]x ; [2,3] [2,4]x ; [3,2] [3,4]x ;
// [2,3,4]x ; [3,2,4]x  -> 10 calls, optimum {2, 3}.
Scenario handCheckable() {
  Scenario s = test::twoWaypointScenario(1500, 800, 100, 30, 20);
  Waypoint w3 = s.waypoints[1];
  w3.id = 3;
  w3.x_m = -900;
  w3.y_m = 1200;
  w3.reward = 20;
  Waypoint w4 = s.waypoints[1];
  w4.id = 4;
  w4.x_m = 300000;
  w4.y_m = 0;
  w4.reward = 100;
  s.waypoints.push_back(w3);
  s.waypoints.push_back(w4);
  s.initial_route = {1, 2, 3, 4, 1};
  return s;
}

}  // namespace

TEST(Backtracking, HandCheckableScenarioInPaperMode) {
  BacktrackingPlanner bt(BacktrackingPlanner::Pruning::OnCallFailure);
  const PlanResult r = bt.solve(buildReplanningProblem(handCheckable()), StopCondition(), nullptr);
  ASSERT_TRUE(r.has_solution);
  EXPECT_EQ(r.status, PlanStatus::Feasible);   // the paper mode does not certify optimality
  EXPECT_EQ(r.best_route, (std::vector<int>{2, 3, 1}));   // first found of the two orders wins the tie
  EXPECT_DOUBLE_EQ(r.best_reward, 41.0 + 10.0 + 20.0);
  EXPECT_EQ(r.counters.calls, 10);
  EXPECT_EQ(r.counters.calls_unique, 10);
  EXPECT_GT(r.counters.legs_uncached, r.counters.legs);   // the prefix cache saves legs
  EXPECT_GE(r.candidates.size(), 2u);
  EXPECT_GE(r.candidates.front().reward, r.candidates.back().reward);
}

TEST(Backtracking, SafeModeIsCertifiedAndAgrees) {
  BacktrackingPlanner safe(BacktrackingPlanner::Pruning::OnPrefixFailure);
  const PlanResult r = safe.solve(buildReplanningProblem(handCheckable()), StopCondition(), nullptr);
  EXPECT_EQ(r.status, PlanStatus::Optimal);
  EXPECT_DOUBLE_EQ(r.best_reward, 71.0);
}

TEST(Backtracking, SafeModeNeverFindsLessThanPaperMode) {
  for (const char* name : {"paper-07wp", "paper-08wp"}) {
    const auto problem = buildReplanningProblem(test::bundledScenario(name));
    const PlanResult bt = BacktrackingPlanner(BacktrackingPlanner::Pruning::OnCallFailure).solve(problem, {}, nullptr);
    const PlanResult safe =
        BacktrackingPlanner(BacktrackingPlanner::Pruning::OnPrefixFailure).solve(problem, {}, nullptr);
    EXPECT_GE(safe.best_reward, bt.best_reward) << name;
  }
}

namespace {

class CountingSink : public ProgressSink {
 public:
  explicit CountingSink(long stop_after = -1, StopCondition stop = {})
      : stop_after_(stop_after), stop_(std::move(stop)) {}
  void report(const ProgressReport& p) override {
    ++reports;
    last = p;
    if (stop_after_ >= 0 && reports >= stop_after_) stop_.requestStop();
  }
  long reports = 0;
  ProgressReport last;

 private:
  long stop_after_;
  StopCondition stop_;
};

}  // namespace

TEST(Backtracking, CallBudgetIsHonouredWithinOneCall) {
  const auto problem = buildReplanningProblem(test::bundledScenario("paper-09wp"));
  for (long budget : {1L, 7L, 50L}) {
    BacktrackingPlanner bt(BacktrackingPlanner::Pruning::OnCallFailure);
    const PlanResult r = bt.solve(problem, StopCondition::maxCalls(budget), nullptr);
    EXPECT_EQ(r.status, PlanStatus::Stopped);
    EXPECT_LE(r.counters.calls, budget);
    EXPECT_GE(r.counters.calls, budget);   // it used the budget, no more
  }
}

TEST(Backtracking, EarlyStopReturnsTheBestSoFar) {
  const auto problem = buildReplanningProblem(test::bundledScenario("paper-09wp"));
  BacktrackingPlanner bt(BacktrackingPlanner::Pruning::OnCallFailure);
  const PlanResult full = bt.solve(problem, {}, nullptr);
  const PlanResult early = bt.solve(problem, StopCondition::maxCalls(full.counters.calls / 4), nullptr);
  EXPECT_EQ(early.status, PlanStatus::Stopped);
  ASSERT_TRUE(early.has_solution);   // going straight home is feasible and found first
  EXPECT_LE(early.best_reward, full.best_reward);
  ASSERT_FALSE(early.history.empty());
  EXPECT_DOUBLE_EQ(early.history.back().best_reward, early.best_reward);
}

TEST(Backtracking, ExternalStopRequestAndProgressSink) {
  const auto problem = buildReplanningProblem(test::bundledScenario("paper-09wp"));
  StopCondition stop;
  stop.requestStop();
  BacktrackingPlanner bt(BacktrackingPlanner::Pruning::OnCallFailure);
  EXPECT_EQ(bt.solve(problem, stop, nullptr).counters.calls, 1);   // stops after the call in progress

  CountingSink sink;
  const PlanResult r = bt.solve(problem, {}, &sink);
  EXPECT_GE(sink.reports, 1);
  EXPECT_EQ(sink.last.calls, r.counters.calls);   // the final report is complete
  EXPECT_DOUBLE_EQ(sink.last.fraction, 1.0);

  const StopCondition cancel;
  CountingSink stopper(1, cancel);  // asks to stop at its first report
  const PlanResult stopped = bt.solve(problem, cancel, &stopper);
  EXPECT_EQ(stopped.status, PlanStatus::Stopped);
  EXPECT_LT(stopped.counters.calls, r.counters.calls);
}

TEST(PlannerRegistry, ListsTheBacktrackingPlannersWithTheirCapabilities) {
  const PlannerRegistry reg = makePlannerRegistry();
  ASSERT_NE(reg.find("bt"), nullptr);
  ASSERT_NE(reg.find("bt-safe"), nullptr);
  EXPECT_FALSE(reg.find("bt")->exact);
  EXPECT_TRUE(reg.find("bt-safe")->exact);
  EXPECT_NE(reg.find(reg.default_planner), nullptr);
  EXPECT_THROW(reg.create("nosuch", {}), std::invalid_argument);
}

}  // namespace pdm
