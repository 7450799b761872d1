// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/route_evaluator.h"

#include <gtest/gtest.h>

#include <latch>
#include <thread>

#include "support/test_scenarios.h"

namespace pdm {
namespace {

std::shared_ptr<const ReplanningProblem> evaluatorProblem(const char* name) {
  return buildReplanningProblem(test::bundledScenario(name));
}

}  // namespace

TEST(RouteEvaluator, PrefixCachingIntegratesOneNewLegPlusTheReturn) {
  RouteEvaluator ev(evaluatorProblem("paper-10wp"));
  ev.evaluate({4, 1});
  EvaluationCounters c = ev.counters();
  EXPECT_EQ(c.calls, 1);
  EXPECT_EQ(c.legs, 2);
  EXPECT_EQ(c.legs_uncached, 2);
  ev.evaluate({4, 8, 1});
  c = ev.counters();
  EXPECT_EQ(c.calls, 2);
  EXPECT_EQ(c.legs, 4);            // 4 -> 8 and 8 -> 1; the leg to 4 came from the cache
  EXPECT_EQ(c.legs_uncached, 5);   // what a simulator without caching flies: 2 + 3
  ev.evaluate({4, 8, 1});
  c = ev.counters();
  EXPECT_EQ(c.calls, 3);
  EXPECT_EQ(c.calls_unique, 2);
  EXPECT_EQ(c.legs, 4);
  EXPECT_GT(c.integrator_steps, 0);
}

TEST(RouteEvaluator, CachedResultsEqualFreshOnes) {
  const auto problem = evaluatorProblem("paper-09wp");
  RouteEvaluator warm(problem);
  warm.evaluate({4, 1});
  warm.evaluate({4, 5, 1});
  const Evaluation cached = warm.evaluate({4, 5, 8, 1});
  RouteEvaluator cold(problem);
  const Evaluation fresh = cold.evaluate({4, 5, 8, 1});
  EXPECT_EQ(cached.feasible, fresh.feasible);
  EXPECT_EQ(cached.failure, fresh.failure);
  EXPECT_DOUBLE_EQ(cached.reward, fresh.reward);
  EXPECT_DOUBLE_EQ(cached.end->battery.q_b, fresh.end->battery.q_b);
  EXPECT_DOUBLE_EQ(cached.end->motor1_temp_k, fresh.end->motor1_temp_k);
}

TEST(RouteEvaluator, RewardCountsTheWholeMissionAndNeedsHome) {
  RouteEvaluator ev(evaluatorProblem("paper-10wp"));
  const Evaluation home = ev.evaluate({1});
  ASSERT_TRUE(home.feasible) << failureReasonName(home.failure);
  EXPECT_DOUBLE_EQ(home.reward, 41.0 + 52.0);   // wp 1 and 2 were reached before the fault
  const Evaluation open = ev.evaluate({4});
  EXPECT_FALSE(open.feasible);
  EXPECT_EQ(open.failure, FailureReason::NotHome);
  EXPECT_GT(home.energy_cost, 0.0);
  // Costs are drops from the start state; the health cost may be negative when the motor cools on the way.
  const Evaluation start = ev.evaluate({});
  EXPECT_NEAR(home.health_index_end + home.health_cost, start.health_index_end, 1e-12);
  EXPECT_NEAR(home.energy_index_end + home.energy_cost, start.energy_index_end, 1e-12);
}

TEST(RouteEvaluator, InfeasibleRouteReportsReasonAndTime) {
  RouteEvaluator ev(evaluatorProblem("paper-10wp"));
  const Evaluation e = ev.evaluate({3, 6, 9, 10, 7, 4, 5, 8, 1});
  EXPECT_FALSE(e.feasible);
  EXPECT_NE(e.failure, FailureReason::None);
  EXPECT_NE(e.failure, FailureReason::NotHome);
  EXPECT_GT(e.failure_time_s, ev.problem().start.t_s);
}

TEST(RouteEvaluator, ConcurrentCallersGetTheSequentialResults) {
  const auto problem = evaluatorProblem("paper-08wp");
  const std::vector<std::vector<int>> paths = {{4, 1}, {4, 5, 1}, {5, 4, 1}, {4, 5, 8, 1}, {8, 5, 4, 1},
                                               {7, 1}, {7, 4, 1}, {3, 1},    {6, 5, 1},    {4, 8, 5, 1}};
  RouteEvaluator sequential(problem);
  std::vector<double> expected;
  for (const auto& p : paths) expected.push_back(sequential.evaluate(p).end->battery.q_b);
  RouteEvaluator shared(problem);
  std::vector<double> got(paths.size());
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t i = t; i < paths.size(); i += 2) got[i] = shared.evaluate(paths[i]).end->battery.q_b;
    });
  for (auto& th : threads) th.join();
  for (std::size_t i = 0; i < paths.size(); ++i) EXPECT_DOUBLE_EQ(got[i], expected[i]) << i;
  EXPECT_EQ(shared.counters().calls, static_cast<long>(paths.size()));
}

// Four threads fly the same paths at once, so they often integrate the same leg together (without the
// rule that the copy kept is the one counted, this run counts some legs two to four times). The counts
// must be the sequential ones: a budget of legs then cuts a search at the same point on any thread count.
TEST(RouteEvaluator, ALegFlownByTwoThreadsAtOnceCountsOnce) {
  const auto problem = evaluatorProblem("paper-08wp");
  const std::vector<std::vector<int>> paths = {{4, 5, 8, 7, 1}, {8, 5, 4, 7, 1}, {7, 4, 5, 8, 1}};
  RouteEvaluator sequential(problem);
  for (const auto& p : paths) sequential.evaluate(p);
  RouteEvaluator shared(problem);
  std::latch start(4);  // all four begin together, on the same first leg
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      start.arrive_and_wait();
      for (const auto& p : paths) shared.evaluate(p);
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(shared.counters().legs, sequential.counters().legs);
  EXPECT_EQ(shared.counters().integrator_steps, sequential.counters().integrator_steps);
  EXPECT_EQ(shared.counters().calls, 4 * sequential.counters().calls);
}

}  // namespace pdm
