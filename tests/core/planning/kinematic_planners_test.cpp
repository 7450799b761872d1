// SPDX-License-Identifier: GPL-3.0-or-later
// The kinematic rung (planning/kinematic_model.h) under the planners: the evaluator flies a point whose
// cost is the route's length; on random orienteering instances (TSPLIB-rounded lengths, a path to a
// different end and a cycle) exact proves the optimum that an independent Held-Karp dynamic programme finds,
// the LP bound of the kinematic rung is never below it, lns and alns return routes within the budget and
// lns reaches the optimum and gives the same route on 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <utility>

#include "mission/point_distance.h"
#include "mission/route_evaluator.h"
#include "planning/alns_planner.h"
#include "planning/exact_planner.h"
#include "planning/kinematic_model.h"
#include "planning/lns_planner.h"
#include "support/random_orienteering_scenario.h"

namespace pdm {
namespace {

// The planner's answers on one and on two threads (which must agree: results do not depend on the count).
template <class Planner>
std::pair<PlanResult, PlanResult> onOneAndTwoThreads(const std::shared_ptr<const ReplanningProblem>& problem,
                                                     typename Planner::Options o) {
  o.threads = 1;
  PlanResult one = Planner(o).solve(problem, {}, nullptr);
  o.threads = 2;
  return {std::move(one), Planner(o).solve(problem, {}, nullptr)};
}

double routeLength(const Scenario& s, const std::vector<int>& route) {
  const std::vector<double> len = legLengthTable(s);
  const std::size_t n = s.waypoints.size();
  double total = 0.0;
  std::size_t at = 0;
  for (int id : route) {
    total += len[at * n + static_cast<std::size_t>(id - 1)];
    at = static_cast<std::size_t>(id - 1);
  }
  return total;
}

struct Case {
  int n, end_id;
  double budget;
  std::uint64_t seed;
};
constexpr Case kCases[] = {{12, 2, 180, 1}, {12, 1, 220, 2}, {13, 2, 150, 3}, {11, 5, 260, 4}};

}  // namespace

TEST(KinematicModel, EvaluatorFliesTheLengthAndStopsAtTheBudget) {
  const Scenario s = test::randomOrienteeringScenario(6, 2, 150, 9);
  const auto problem = buildReplanningProblem(s);
  EXPECT_EQ(problem->terminals, std::vector<int>{2});
  EXPECT_EQ(problem->candidates, (std::vector<int>{3, 4, 5, 6}));
  RouteEvaluator ev(problem);
  const std::vector<int> route{4, 3, 2};
  const Evaluation e = ev.evaluate(route);
  const double length = routeLength(s, route);
  if (length <= 150) {
    ASSERT_TRUE(e.feasible) << failureReasonName(e.failure);
    EXPECT_DOUBLE_EQ(e.end->t_s, length) << "unit speed: the time is the length";
    EXPECT_EQ(e.reward, s.waypoints[3].reward + s.waypoints[2].reward + s.waypoints[1].reward);
  }
  Scenario tight = s;
  tight.kinematic->budget = length - 1.0;
  const Evaluation over = RouteEvaluator(buildReplanningProblem(tight)).evaluate(route);
  EXPECT_FALSE(over.feasible);
  EXPECT_EQ(over.failure, FailureReason::Budget);
  EXPECT_FALSE(ev.evaluate({4, 3}).feasible) << "a route must end at planning.end_id";
}

TEST(KinematicModel, ExactProvesTheHeldKarpOptimumAndTheBoundHoldsIt) {
  for (const Case& c : kCases) {
    SCOPED_TRACE("n " + std::to_string(c.n) + " end " + std::to_string(c.end_id) + " seed " +
                 std::to_string(c.seed));
    const Scenario s = test::randomOrienteeringScenario(c.n, c.end_id, c.budget, c.seed);
    const double optimum = test::kinematicOptimum(s);
    const auto problem = buildReplanningProblem(s);
    const PlanResult r = ExactPlanner().solve(problem, {}, nullptr);
    ASSERT_TRUE(r.has_solution);
    EXPECT_EQ(r.status, PlanStatus::Optimal);
    EXPECT_EQ(r.best_reward, optimum);
    EXPECT_EQ(r.best_route.back(), c.end_id);
    EXPECT_LE(routeLength(s, r.best_route), c.budget);

    const KinematicModel model(problem);
    for (const bool strong : {false, true}) {
      BoundOptions o;
      o.strong = strong;
      const NodeBounds root = model.makeBounds(o)->evaluate(problem->start, problem->candidates,
                                                            -std::numeric_limits<double>::infinity());
      EXPECT_GE(root.upper_bound, optimum) << (strong ? "LP" : "reachability") << " bound";
    }
  }
}

// Larger instances (17-18 points; tests/core/planning/orienteering_bnb_test.cpp checks the LP branch and
// bound's branching and fixing on its own): exact proves the Held-Karp optimum with the same route on 1 and
// 2 threads. A weak warm start (few calls) leaves more of the proof to the search.
TEST(KinematicModel, ExactProvesTheOptimumOfLargerInstancesWhateverTheThreads) {
  constexpr Case kLarger[] = {{17, 2, 230, 31}, {17, 1, 260, 32}, {18, 2, 250, 33}};
  for (const Case& c : kLarger) {
    SCOPED_TRACE("seed " + std::to_string(c.seed));
    const Scenario s = test::randomOrienteeringScenario(c.n, c.end_id, c.budget, c.seed);
    const double optimum = test::kinematicOptimum(s);
    const auto problem = buildReplanningProblem(s);
    ExactPlanner::Options o;
    o.warm_start_calls = 20;
    const auto [one, two] = onOneAndTwoThreads<ExactPlanner>(problem, o);
    ASSERT_TRUE(one.has_solution);
    EXPECT_EQ(one.status, PlanStatus::Optimal);
    EXPECT_EQ(one.best_reward, optimum);
    EXPECT_LE(routeLength(s, one.best_route), c.budget);
    EXPECT_EQ(one.best_route, two.best_route);
    EXPECT_EQ(two.status, PlanStatus::Optimal);
  }
}

TEST(KinematicModel, HeuristicsReturnRoutesWithinTheBudgetWhateverTheThreads) {
  for (const Case& c : kCases) {
    SCOPED_TRACE("seed " + std::to_string(c.seed));
    const Scenario s = test::randomOrienteeringScenario(c.n, c.end_id, c.budget, c.seed);
    const double optimum = test::kinematicOptimum(s);
    const auto problem = buildReplanningProblem(s);
    LnsPlanner::Options lo;
    lo.rounds = 300;
    const auto [one, two] = onOneAndTwoThreads<LnsPlanner>(problem, lo);
    ASSERT_TRUE(one.has_solution);
    EXPECT_EQ(one.best_route, two.best_route);
    EXPECT_LE(routeLength(s, one.best_route), c.budget);
    EXPECT_EQ(one.best_reward, optimum) << "lns on a dozen points";

    AlnsPlanner::Options ao;
    ao.rounds = 300;
    ao.threads = 1;
    const PlanResult alns = AlnsPlanner(ao).solve(problem, {}, nullptr);
    ASSERT_TRUE(alns.has_solution);
    EXPECT_LE(routeLength(s, alns.best_route), c.budget);
    EXPECT_LE(alns.best_reward,
              optimum);  // alns, made for the simulator, may stop short (24 of 28 on seed 3)
    EXPECT_EQ(alns.best_route.back(), c.end_id);
  }
}

// A deadline or a Cancel must be kept inside one bound evaluation (the LP's cut loop and its branch and
// bound can run for seconds on 64 points): once BoundOptions::stop_requested says so the evaluation ends
// within a step, and the bound it had reached is still admissible, only no tighter than the full one.
TEST(KinematicModel, ABoundCutShortByAStopRequestStaysAdmissible) {
  for (const Case& c : kCases) {
    SCOPED_TRACE("seed " + std::to_string(c.seed));
    const Scenario s = test::randomOrienteeringScenario(c.n, c.end_id, c.budget, c.seed);
    const double optimum = test::kinematicOptimum(s);
    const auto problem = buildReplanningProblem(s);
    const KinematicModel model(problem);
    const double no_cutoff = -std::numeric_limits<double>::infinity();
    BoundOptions full;
    full.strong = true;
    const double full_bound =
        model.makeBounds(full)->evaluate(problem->start, problem->candidates, no_cutoff).upper_bound;
    for (const int answer_at : {1, 2, 4}) {
      int asked = 0, asked_after = 0;
      BoundOptions o;
      o.strong = true;
      o.stop_requested = [&] {
        ++asked;
        if (asked > answer_at) ++asked_after;
        return asked >= answer_at;
      };
      const NodeBounds b = model.makeBounds(o)->evaluate(problem->start, problem->candidates, no_cutoff);
      EXPECT_GE(b.upper_bound, optimum) << "stopped at question " << answer_at;
      EXPECT_GE(b.upper_bound, full_bound) << "a bound cut short is never tighter than the full one";
      // The cut loop ends at the first yes and the branch and bound at the next node: one more question.
      EXPECT_LE(asked_after, 1) << "stopped at question " << answer_at;
    }
  }
}

}  // namespace pdm
