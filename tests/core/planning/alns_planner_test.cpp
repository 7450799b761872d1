// SPDX-License-Identifier: GPL-3.0-or-later
// The `alns` heuristic and its energy model: the model prices routes within the battery's internal loss of
// what the simulator spends; the planner is deterministic for a seed on any number of threads, reaches the
// optimum of small healthy missions, and stops early with a route that flies.
#include "planning/alns_planner.h"

#include <gtest/gtest.h>

#include "brute_force.h"
#include "expect_flies.h"
#include "mission/seeded_random.h"
#include "planning/battery_energy_budget.h"
#include "planning/planned_route.h"
#include "planning/route_energy_model.h"
#include "small_problems.h"

namespace pdm {
namespace {

PlanResult runAlns(const std::shared_ptr<const ReplanningProblem>& problem, AlnsPlanner::Options o,
                   const StopCondition& stop = {}) {
  return AlnsPlanner(o).solve(problem, stop, nullptr);
}

}  // namespace

TEST(RouteEnergyModel, PricesRoutesWithinTheBatteryLossOfWhatTheSimulatorSpends) {
  long routes = 0;
  for (const char* name : {"preflight-15wp-s1", "paper-10wp"}) {
    SCOPED_TRACE(name);
    const auto problem = buildReplanningProblem(test::bundledScenario(name));
    const RouteEnergyModel model(*problem);
    LegMemo memo(model);
    const BatteryEnergyBudget budget(problem->model->battery(), problem->start.battery.q_b);
    RouteEvaluator ev(problem);
    SeededRandom rng(3);
    for (int k = 0; k < 30; ++k) {
      std::vector<int> body = problem->candidates;
      for (std::size_t i = body.size(); i > 1; --i)
        std::swap(body[i - 1], body[static_cast<std::size_t>(rng.uniformInt(0, static_cast<long>(i) - 1))]);
      body.resize(
          static_cast<std::size_t>(rng.uniformInt(1, std::min<long>(8, static_cast<long>(body.size())))));
      PlannedRoute plan(memo, problem->home_id);
      plan.set(body);
      std::vector<int> route = body;
      route.push_back(problem->home_id);
      const Evaluation e = ev.evaluate(route);
      if (!e.feasible) continue;
      ++routes;
      const double spent =
          budget.energyAbove(problem->start.battery.q_b) - budget.energyAbove(e.end->battery.q_b);
      // The budget counts the pack's internal loss on top of what the load draws: a few per cent.
      EXPECT_GE(spent, plan.energy()) << k;
      EXPECT_LE(spent, 1.08 * plan.energy()) << k;
    }
  }
  EXPECT_GE(routes, 20);
}

TEST(PlannedRoute, KeepsTheSameEnergyWhateverTheEditsThatLedToARoute) {
  const auto problem = buildReplanningProblem(test::bundledScenario("preflight-15wp-s1"));
  const RouteEnergyModel model(*problem);
  LegMemo memo(model);
  PlannedRoute edited(memo, problem->home_id);
  edited.set({5, 4, 15, 10});
  const double before = edited.energy();
  // At the end of the route the insertion price is exact: only the legs it replaces change.
  const double priced = edited.insertionEnergy(13, 4);
  edited.set({5, 4, 15, 10, 13});
  EXPECT_NEAR(edited.energy() - before, priced, 1e-6 * before);
  edited.set({5, 7, 10, 13});
  LegMemo fresh_memo(model);
  PlannedRoute fresh(fresh_memo, problem->home_id);
  fresh.set({5, 7, 10, 13});
  EXPECT_NEAR(edited.energy(), fresh.energy(), 1e-9 * fresh.energy());
  EXPECT_GT(edited.removalSaving(1), 0.0);  // leaving out a waypoint saves energy here
}

// Runs `o` on one and on two threads, expects the same routes, reward and calls, returns the first.
PlanResult sameOnOneAndTwoThreads(const std::shared_ptr<const ReplanningProblem>& problem,
                                  AlnsPlanner::Options o) {
  o.threads = 1;
  const PlanResult one = runAlns(problem, o);
  o.threads = 2;
  const PlanResult two = runAlns(problem, o);
  EXPECT_TRUE(one.has_solution);
  EXPECT_EQ(one.best_route, two.best_route);
  EXPECT_EQ(one.best_reward, two.best_reward);
  EXPECT_EQ(one.counters.calls, two.counters.calls);
  EXPECT_EQ(one.candidates.size(), two.candidates.size());
  for (std::size_t i = 0; i < std::min(one.candidates.size(), two.candidates.size()); ++i)
    EXPECT_EQ(one.candidates[i].route, two.candidates[i].route);
  return one;
}

TEST(AlnsPlanner, TheSameSeedGivesTheSameRoutesOnOneAndTwoThreads) {
  const auto problem = buildReplanningProblem(test::bundledScenario("preflight-15wp-s3"));
  AlnsPlanner::Options o;
  o.seed = 5;
  o.rounds = 12;
  const PlanResult one = sameOnOneAndTwoThreads(problem, o);
  o.seed = 6;
  const PlanResult other = runAlns(problem, o);
  EXPECT_NE(other.counters.calls, one.counters.calls);  // another seed walks elsewhere
  test::expectFlies(problem, one);
}

TEST(AlnsPlanner, RestartsKeepTheBestRouteAndTheSameResultOnOneAndTwoThreads) {
  const auto problem = buildReplanningProblem(test::bundledScenario("preflight-15wp-s3"));
  AlnsPlanner::Options o;
  o.seed = 5;
  o.rounds = 80;
  o.restart_after = 0;
  const PlanResult never = runAlns(problem, o);
  o.restart_after = 4;  // starts over after every 4 rounds without a better route
  const PlanResult one = sameOnOneAndTwoThreads(problem, o);
  EXPECT_NE(one.counters.calls, never.counters.calls);  // the restarts simulated other routes
  test::expectFlies(problem, one);
  // A restart forgets the walkers' routes, never the best one found: the answer only ever improved.
  for (std::size_t i = 1; i < one.history.size(); ++i)
    EXPECT_GT(one.history[i].best_reward, one.history[i - 1].best_reward);
  AlnsPlanner::Options bad;
  bad.restart_after = -2;
  EXPECT_TRUE(bad.problem().has_value());
}

TEST(AlnsPlanner, TheExchangeDescentReachesTheOptimumWhereTheWalkersStallBelowIt) {
  // On preflight-20wp-s1 (optimum 1023, proven by exact) the walkers of seed 7 settle on 1005: waypoint 11
  // where 17, worth 18 more, flies too, but the model prices that route 2.4 % over the capacity the walkers
  // keep to, so no repair tries it. A fixed budget of rounds, so that the machine's speed does not matter.
  const auto problem = buildReplanningProblem(test::bundledScenario("preflight-20wp-s1"));
  AlnsPlanner::Options o;
  o.seed = 7;
  o.rounds = 500;
  o.exchange = false;
  const PlanResult stalled = runAlns(problem, o);
  EXPECT_LT(stalled.best_reward, 1023.0);
  o.exchange = true;
  const PlanResult one = sameOnOneAndTwoThreads(problem, o);
  EXPECT_DOUBLE_EQ(one.best_reward, 1023.0);
  test::expectFlies(problem, one);
}

TEST(AlnsPlanner, ReachesTheOptimumOfSmallHealthyMissions) {
  for (const auto& [label, problem] : test::healthyProblems()) {
    SCOPED_TRACE(label);
    const test::BruteForceResult brute = test::bruteForce(problem);
    AlnsPlanner::Options o;
    o.rounds = 40;
    const PlanResult r = runAlns(problem, o);
    test::expectFlies(problem, r);
    EXPECT_DOUBLE_EQ(r.best_reward, brute.best_reward);
    EXPECT_EQ(r.status, PlanStatus::Feasible);  // a heuristic never claims the optimum
  }
}

TEST(AlnsPlanner, ACallBudgetStopsItWithTheBestRouteSoFar) {
  const auto problem = buildReplanningProblem(test::bundledScenario("preflight-25wp-s1"));
  const PlanResult r = runAlns(problem, {}, StopCondition::maxCalls(30));
  EXPECT_EQ(r.status, PlanStatus::Stopped);
  test::expectFlies(problem, r);
  EXPECT_GE(r.counters.calls, 30);
  ASSERT_FALSE(r.history.empty());
  for (std::size_t i = 1; i < r.history.size(); ++i)
    EXPECT_GT(r.history[i].best_reward, r.history[i - 1].best_reward);
}

TEST(AlnsPlanner, IsRegisteredWithItsParameters) {
  const PlannerRegistry registry = makePlannerRegistry();
  const PlannerInfo* info = registry.find("alns");
  ASSERT_NE(info, nullptr);
  EXPECT_TRUE(info->anytime);
  EXPECT_TRUE(info->deterministic);
  EXPECT_FALSE(info->exact);
  PlannerParams params = registry.paramsFor("alns");
  EXPECT_EQ(params.getInt("seed"), 1);
  EXPECT_NO_THROW(params.set("walkers", "8"));
  EXPECT_THROW(params.set("walkers", "0"), ConfigurationError);
  EXPECT_EQ(registry.create("alns", params)->name(), "alns");
  EXPECT_FALSE(AlnsPlanner::Options().problem().has_value());
  AlnsPlanner::Options bad;
  bad.removal_share = 0.0;
  EXPECT_TRUE(bad.problem().has_value());
}

}  // namespace pdm
