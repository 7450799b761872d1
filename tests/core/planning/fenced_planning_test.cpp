// SPDX-License-Identifier: GPL-3.0-or-later
// Planning with geofences and rally points (docs/formats.md "Geofences and rally points"): the exact
// planners still equal brute force when legs detour around no-fly zones and routes may end at a rally
// point; every bound stays above the best completion brute force finds; every planner of the registry
// returns a route whose flown track keeps the fence.
#include <gtest/gtest.h>

#include <cmath>

#include "brute_force.h"
#include "expect_flies.h"
#include "fenced_problems.h"
#include "mission/route_prediction.h"
#include "planning/backtracking_planner.h"
#include "planning/exact_planner.h"
#include "planning/planner_registry.h"
#include "planning/route_bounds.h"

namespace pdm {
namespace {

// The least clearance (beyond the margin) of a prediction's track from the fence; +inf without a breach
// (the check: every sample keeps the margin less 1 m, the samples being a second apart).
bool trackKeepsFence(const ReplanningProblem& problem, const std::vector<int>& route,
                     long* detours = nullptr) {
  const RoutePrediction p = predictRoute(problem, route, 1.0);
  if (!p.outcome.ok()) return false;
  const FenceGeometry fence(*problem.scenario.geofence);
  for (const FlownLeg& leg : p.legs)
    if (detours) *detours += leg.detour.empty() ? 0 : 1;
  for (const TrajectorySample& s : p.trajectory.samples)
    if (s.t_s >= problem.start.t_s && !fence.keeps(Vec2{s.x_m, s.y_m}, -1.0)) return false;
  return true;
}

TEST(FencedPlanning, ExactPlannersMatchBruteForceWithZonesAndRallyPoints) {
  int solved = 0, rally_optima = 0;
  long detours = 0;
  for (const auto& [label, problem] : test::fencedProblems()) {
    SCOPED_TRACE(label);
    ASSERT_TRUE(problem->scenario.geofence);
    const test::BruteForceResult brute = test::bruteForce(problem);
    const PlanResult exact = ExactPlanner().solve(problem, {}, nullptr);
    const PlanResult bt =
        BacktrackingPlanner(BacktrackingPlanner::Pruning::OnPrefixFailure).solve(problem, {}, nullptr);
    ASSERT_EQ(exact.has_solution, std::isfinite(brute.best_reward));
    ASSERT_EQ(bt.has_solution, exact.has_solution);
    if (!exact.has_solution) continue;
    ++solved;
    EXPECT_EQ(exact.status, PlanStatus::Optimal);
    EXPECT_DOUBLE_EQ(exact.best_reward, brute.best_reward);
    EXPECT_DOUBLE_EQ(bt.best_reward, brute.best_reward);
    EXPECT_EQ(exact.best_route, brute.widest_route);
    test::expectFlies(problem, exact);
    EXPECT_TRUE(trackKeepsFence(*problem, exact.best_route, &detours));
    if (problem->scenario.findRallyPoint(exact.best_route.back())) ++rally_optima;
  }
  EXPECT_GE(solved, 4);
  EXPECT_GT(detours, 0) << "some optimal route flies around a zone: the test is not vacuous";
  RecordProperty("rally_optima", rally_optima);
}

TEST(FencedPlanning, BoundsStayAdmissibleWithDetoursAndRallyPoints) {
  long nodes = 0, terminals_cut = 0;
  for (const auto& [label, problem] : test::fencedProblems()) {
    SCOPED_TRACE(label);
    const RouteBounds bounds(problem);
    const test::BruteForceResult brute = test::bruteForce(problem);
    RouteEvaluator ev(problem);
    for (const auto& [prefix, best] : brute.best_from) {
      const Evaluation e = ev.evaluatePrefix(prefix);
      if (!e.feasible) continue;
      ++nodes;
      const std::vector<int> open = test::unvisitedAfter(*problem, prefix);
      const RouteBounds::NodeBounds nb = bounds.evaluate(*e.end, open);
      EXPECT_GE(nb.upper_bound, best) << "prefix of " << prefix.size();
      for (std::size_t i = 0; i < open.size(); ++i) {
        std::vector<int> child = prefix;
        child.push_back(open[i]);
        EXPECT_GE(nb.child_bound[i], brute.best_from.at(child)) << "child " << open[i];
      }
      ASSERT_EQ(nb.terminal_reachable.size(), problem->terminals.size());
      for (std::size_t t = 0; t < problem->terminals.size(); ++t) {
        if (nb.terminal_reachable[t]) continue;
        ++terminals_cut;
        std::vector<int> route = prefix;
        route.push_back(problem->terminals[t]);
        EXPECT_FALSE(ev.evaluate(route).feasible) << "terminal " << problem->terminals[t];
      }
      // The first leg's bound replicates the detoured leg the simulator flies: below what it spends.
      for (int id : open) {
        std::vector<int> child = prefix;
        child.push_back(id);
        const Evaluation c = ev.evaluatePrefix(child);
        if (!c.feasible) continue;
        const LegCost first = bounds.firstLeg(*e.end, id);
        EXPECT_LE(first.energy_j, bounds.energyBudget(*e.end) - bounds.energyBudget(*c.end))
            << "leg to " << id;
      }
    }
  }
  EXPECT_GT(nodes, 50);
  EXPECT_GT(terminals_cut, 0);
}

TEST(FencedPlanning, EveryPlannerReturnsARouteThatKeepsTheFence) {
  const auto problems = test::fencedProblems();
  const PlannerRegistry registry = makePlannerRegistry();
  for (const std::string& name : registry.names()) {
    SCOPED_TRACE(name);
    for (std::size_t k = 0; k < 3 && k < problems.size(); ++k) {
      const auto& problem = problems[k].problem;
      auto planner = registry.create(name, registry.paramsFor(name));
      const PlanResult r = planner->solve(problem, StopCondition::maxCalls(3000), nullptr);
      if (!r.has_solution) continue;
      test::expectFlies(problem, r);
      EXPECT_TRUE(trackKeepsFence(*problem, r.best_route)) << problems[k].label;
      for (const Candidate& c : r.candidates) EXPECT_TRUE(c.feasible);
    }
  }
}

}  // namespace
}  // namespace pdm
