// SPDX-License-Identifier: GPL-3.0-or-later
// The exact planner against brute force and the exact backtracking planner: the same optimum on random
// small scenarios and on the paper's, with fewer legs integrated, and anytime behaviour when stopped.
#include "planning/exact_planner.h"

#include <gtest/gtest.h>

#include "brute_force.h"
#include "expect_flies.h"
#include "planning/backtracking_planner.h"
#include "small_problems.h"

namespace pdm {
namespace {

PlanResult solveWith(Planner&& planner, const std::shared_ptr<const ReplanningProblem>& problem,
                     const StopCondition& stop = {}) {
  return planner.solve(problem, stop, nullptr);
}

}  // namespace

TEST(ExactPlanner, MatchesBruteForceAndBacktrackingOnRandomSmallScenarios) {
  std::vector<test::NamedProblem> problems = test::smallProblems();
  for (const auto& [n, seed] : {std::pair{5, 11}, {6, 13}, {7, 15}, {7, 16}})
    problems.push_back({"random " + std::to_string(n) + " wp seed " + std::to_string(seed),
                        buildReplanningProblem(test::randomScenario(n, seed))});
  int solved = 0;
  for (const auto& [label, problem] : problems) {
    SCOPED_TRACE(label);
    const test::BruteForceResult brute = test::bruteForce(problem);
    const PlanResult exact = solveWith(ExactPlanner(), problem);
    const PlanResult unbounded = solveWith(ExactPlanner(ExactPlanner::Bound::None), problem);
    const PlanResult bt =
        solveWith(BacktrackingPlanner(BacktrackingPlanner::Pruning::OnPrefixFailure), problem);
    ASSERT_EQ(bt.has_solution, std::isfinite(brute.best_reward));
    ASSERT_EQ(exact.has_solution, bt.has_solution);
    if (!exact.has_solution) {
      EXPECT_EQ(exact.status, PlanStatus::Infeasible);
      continue;
    }
    ++solved;
    EXPECT_EQ(exact.status, PlanStatus::Optimal);
    EXPECT_DOUBLE_EQ(exact.best_reward, brute.best_reward);
    EXPECT_DOUBLE_EQ(bt.best_reward, brute.best_reward);
    EXPECT_DOUBLE_EQ(unbounded.best_reward, brute.best_reward);
    // Ties go to the larger margin, in every exact planner.
    EXPECT_EQ(exact.best_route, brute.widest_route);
    EXPECT_EQ(bt.best_route, brute.widest_route);
    EXPECT_EQ(unbounded.best_route, brute.widest_route);
    EXPECT_DOUBLE_EQ(exact.best.margin, brute.best_margin);
    test::expectFlies(problem, exact);
    EXPECT_LE(exact.counters.legs, unbounded.counters.legs);
    EXPECT_LE(exact.counters.legs, bt.counters.legs);
  }
  EXPECT_GE(solved, 10);
}

TEST(ExactPlanner, WithTheCompletionTableMatchesBruteForceBeforeTakeOffAndAfterAFault) {
  std::vector<test::NamedProblem> problems = test::healthyProblems();
  for (auto& p : test::smallProblems()) problems.push_back(p);
  ExactPlanner::Options on, off, warm;
  on.table = ExactPlanner::Table::On;
  on.warm_start = off.warm_start = off.table = ExactPlanner::Table::Off;
  warm.table = warm.warm_start = ExactPlanner::Table::On;
  int solved = 0;
  for (const auto& [label, problem] : problems) {
    SCOPED_TRACE(label);
    const test::BruteForceResult brute = test::bruteForce(problem);
    const PlanResult tabled = solveWith(ExactPlanner(on), problem);
    const PlanResult plain = solveWith(ExactPlanner(off), problem);
    const PlanResult warmed = solveWith(ExactPlanner(warm), problem);
    EXPECT_EQ(warmed.best_route, brute.widest_route);  // starting from the heuristic's route changes nothing proven
    EXPECT_EQ(warmed.status, PlanStatus::Optimal);
    ASSERT_EQ(tabled.has_solution, std::isfinite(brute.best_reward));
    if (!tabled.has_solution) continue;
    ++solved;
    EXPECT_EQ(tabled.status, PlanStatus::Optimal);
    EXPECT_DOUBLE_EQ(tabled.best_reward, brute.best_reward);
    EXPECT_EQ(tabled.best_route, brute.widest_route);  // ties to the larger margin, as without the table
    EXPECT_EQ(tabled.best_route, plain.best_route);
    test::expectFlies(problem, tabled);
    if (label.find("healthy") != std::string::npos) {
      EXPECT_LE(tabled.counters.legs, plain.counters.legs);
    }
  }
  EXPECT_GE(solved, 12);
}

TEST(ExactPlanner, MatchesBacktrackingOnThePaperScenariosWithFewerLegs) {
  for (const char* name : {"paper-07wp", "paper-08wp"}) {
    SCOPED_TRACE(name);
    const auto problem = buildReplanningProblem(test::bundledScenario(name));
    const PlanResult exact = solveWith(ExactPlanner(), problem);
    const PlanResult bt =
        solveWith(BacktrackingPlanner(BacktrackingPlanner::Pruning::OnPrefixFailure), problem);
    ASSERT_TRUE(bt.has_solution);
    EXPECT_EQ(exact.status, PlanStatus::Optimal);
    EXPECT_DOUBLE_EQ(exact.best_reward, bt.best_reward);
    test::expectFlies(problem, exact);
    if (std::string(name) == "paper-08wp") {
      EXPECT_LT(exact.counters.legs, bt.counters.legs);
      EXPECT_LT(exact.counters.calls, bt.counters.calls);
    }
  }
}

// Paper-10's optimum 377 is earned by several orders; the one at 69.95 C (7, 8, 4, 9) must lose the tie to
// the one with the most margin (4, 8, 9, 7 at 60.7 C), and exact, bt-safe and beam agree on it.
TEST(ExactPlanner, BreaksTiesOfTheOptimumByTheLargerMargin) {
  const auto problem = buildReplanningProblem(test::bundledScenario("paper-10wp"));
  const PlanResult exact = solveWith(ExactPlanner(), problem);
  const PlanResult safe = solveWith(BacktrackingPlanner(BacktrackingPlanner::Pruning::OnPrefixFailure), problem);
  const PlanResult paper = solveWith(BacktrackingPlanner(BacktrackingPlanner::Pruning::OnCallFailure), problem);
  ASSERT_TRUE(exact.has_solution);
  EXPECT_EQ(exact.status, PlanStatus::Optimal);
  EXPECT_DOUBLE_EQ(exact.best_reward, 377.0);
  EXPECT_EQ(exact.best_route, safe.best_route);
  EXPECT_DOUBLE_EQ(exact.best.margin, safe.best.margin);
  EXPECT_NE(exact.best_route, (std::vector<int>{7, 8, 4, 9, 1}));
  EXPECT_LT(exact.best.max_motor_temp_c, 65.0);
  // The paper mode keeps Algorithm 1's first found route among the ties, whatever its margin.
  EXPECT_DOUBLE_EQ(paper.best_reward, 377.0);
  EXPECT_LE(paper.best.margin, exact.best.margin);
  RouteEvaluator ev(problem);
  EXPECT_GT(ev.evaluate(exact.best_route).margin, ev.evaluate({7, 8, 4, 9, 1}).margin + 0.1);
}

TEST(ExactPlanner, StoppedEarlyReturnsTheBestFeasibleRouteSoFar) {
  const auto problem = buildReplanningProblem(test::bundledScenario("paper-08wp"));
  const PlanResult full = solveWith(ExactPlanner(), problem);
  ASSERT_TRUE(full.has_solution);
  ASSERT_GT(full.counters.legs, 4);
  const PlanResult cut = solveWith(ExactPlanner(), problem, StopCondition::maxLegs(full.counters.legs / 2));
  EXPECT_EQ(cut.status, PlanStatus::Stopped);
  EXPECT_LE(cut.counters.legs, full.counters.legs / 2 + 2);  // stops within a leg or two of the budget
  if (cut.has_solution) {
    test::expectFlies(problem, cut);
    EXPECT_LE(cut.best_reward, full.best_reward);
  }
  // The history of improvements rises strictly and ends at the optimum.
  ASSERT_FALSE(full.history.empty());
  for (std::size_t i = 1; i < full.history.size(); ++i)
    EXPECT_GT(full.history[i].best_reward, full.history[i - 1].best_reward);
  EXPECT_DOUBLE_EQ(full.history.back().best_reward, full.best_reward);
}

TEST(ExactPlanner, IsRegisteredAsTheDefaultExactPlanner) {
  const PlannerRegistry registry = makePlannerRegistry();
  const PlannerInfo* info = registry.find("exact");
  ASSERT_NE(info, nullptr);
  EXPECT_TRUE(info->exact);
  EXPECT_TRUE(info->anytime);
  EXPECT_EQ(registry.default_planner, "exact");
  PlannerParams params = registry.paramsFor("exact");
  EXPECT_EQ(params.getChoice("bound"), "full");
  EXPECT_NO_THROW(params.set("bound", "none"));
  EXPECT_THROW(params.set("bound", "sometimes"), ConfigurationError);
  EXPECT_EQ(registry.create("exact", params)->name(), "exact");
}

}  // namespace pdm
