// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/route_local_search.h"

#include <gtest/gtest.h>

#include <limits>

#include "planning/backtracking_planner.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

std::shared_ptr<const ReplanningProblem> localSearchProblem(const char* name) {
  return buildReplanningProblem(test::bundledScenario(name));
}

}  // namespace

TEST(RouteLocalSearch, ClimbsFromTheStraightReturnToABetterFeasibleRoute) {
  for (const char* name : {"paper-08wp", "paper-10wp"}) {
    const auto problem = localSearchProblem(name);
    const double optimum = BacktrackingPlanner(BacktrackingPlanner::Pruning::OnPrefixFailure)
                               .solve(problem, {}, nullptr)
                               .best_reward;
    SearchContext ctx(problem, {}, nullptr, "test");
    RouteArchive archive(ctx);
    const FlightTimeEstimate times(*problem);
    RouteLocalSearch search(archive, *problem, times);
    const std::vector<int> start{problem->home_id};
    const double start_reward = archive.evaluate(start)->reward;
    const std::vector<int> best = search.improve(start);
    ASSERT_FALSE(best.empty());
    EXPECT_EQ(best.back(), problem->home_id);
    const Evaluation* e = archive.evaluate(best);
    ASSERT_TRUE(e->feasible) << name;
    EXPECT_GT(e->reward, start_reward) << name;
    EXPECT_LE(e->reward, optimum) << name;
    EXPECT_GT(search.acceptedMoves(), 0);
    EXPECT_FALSE(search.stopped());
    EXPECT_DOUBLE_EQ(ctx.bestReward(), e->reward);  // every move was offered to the context
  }
}

TEST(RouteLocalSearch, AnUnhelpfulBoundSkipsEveryMove) {
  const auto problem = localSearchProblem("paper-10wp");
  SearchContext ctx(problem, {}, nullptr, "test");
  RouteArchive archive(ctx);
  const FlightTimeEstimate times(*problem);
  // A bound of -inf says no route through any change gets home: nothing is worth flying.
  RouteLocalSearch search(archive, *problem, times, [](const std::vector<int>&, int) {
    return -std::numeric_limits<double>::infinity();
  });
  EXPECT_EQ(search.improve({problem->home_id}), std::vector<int>{problem->home_id});
  EXPECT_EQ(ctx.evaluator().counters().calls, 1);
}

TEST(RouteLocalSearch, StopsWithTheBestRouteSoFar) {
  const auto problem = localSearchProblem("paper-10wp");
  SearchContext ctx(problem, StopCondition::maxCalls(3), nullptr, "test");
  RouteArchive archive(ctx);
  const FlightTimeEstimate times(*problem);
  RouteLocalSearch search(archive, *problem, times);
  const std::vector<int> best = search.improve({problem->home_id});
  EXPECT_TRUE(search.stopped());
  EXPECT_LE(ctx.evaluator().counters().calls, 3);
  EXPECT_TRUE(archive.evaluate(best)->feasible);  // memoised: no call
}

}  // namespace pdm
