// SPDX-License-Identifier: GPL-3.0-or-later
// Risk-aware planning (docs/uncertainty.md section 5): on K common samples a route is feasible when at most
// floor(risk K) of them fail; exact proves the optimum of that problem (brute force over the same samples
// agrees, tie-break by fewer failures and then the larger margin included), beam and bt-safe find it, the
// result does not depend on the thread count, and on paper-10 the risk-aware optimum avoids the route at the
// thermal limit.
#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "../planning/small_problems.h"
#include "planning/planner_registry.h"
#include "planning/route_score.h"
#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty/sampled_evaluator.h"
#include "uncertainty_test_support.h"

namespace pdm {
namespace {

struct Best {
  bool found = false;
  RouteScore score;
  std::vector<int> route;
};

// Every order of every subset of the candidates, on the samples; the best by the margin tie rule.
Best bruteForce(const std::shared_ptr<const ReplanningProblem>& p) {
  SampledEvaluator ev(p);
  Best best;
  std::vector<int> prefix;
  std::function<void()> visit = [&] {
    std::vector<int> route = prefix;
    route.push_back(p->home_id);
    const Evaluation e = ev.evaluate(route);
    if (e.feasible) {
      const RouteScore s{e.reward, e.failures, e.margin};
      if (!best.found || scoreBetter(s, best.score, TieRule::Margin)) best = {true, s, route};
    }
    if (!ev.evaluatePrefix(prefix).feasible) return;
    for (int id : p->candidates) {
      if (std::find(prefix.begin(), prefix.end(), id) != prefix.end()) continue;
      prefix.push_back(id);
      visit();
      prefix.pop_back();
    }
  };
  visit();
  return best;
}

UncertaintySettings smallUncertainty() {
  UncertaintySettings u;
  u.initial_state.soc_sigma = 0.02;
  u.initial_state.motor_temp_sigma_c = 2.0;
  u.fault.efficiency_sigma = 0.05;
  u.battery.capacity_rel_sigma = 0.05;
  u.motor.heat_transfer_rel_sigma = 0.1;
  u.wind.speed_sigma_mps = 2.0;
  u.wind.direction_sigma_deg = 90.0;
  return u;
}

PlanResult plan(const std::string& name, const std::shared_ptr<const ReplanningProblem>& p) {
  const PlannerRegistry registry = makePlannerRegistry();
  return registry.create(name, registry.paramsFor(name))->solve(p, {}, nullptr);
}

std::shared_ptr<const ReplanningProblem> risky(const Scenario& s, const UncertaintySettings& u, int k,
                                               double risk, int threads = 2) {
  ChanceOptions c;
  c.samples = k;
  c.risk = risk;
  c.seed = 5;
  c.threads = threads;
  return chanceConstrainedProblem(buildReplanningProblem(s), u, c);
}

}  // namespace

TEST(SampledPlanning, ExactEqualsBruteForceOverTheSameSamples) {
  int compared = 0;
  for (const test::NamedProblem& np : test::smallProblems()) {
    if (np.label.find("7 wp") != std::string::npos) continue;  // keep the brute force small
    SCOPED_TRACE(np.label);
    Scenario s = np.problem->scenario;
    s.environment = Environment{WindForecast{3.0, 200.0}, std::nullopt};
    const auto p = risky(s, smallUncertainty(), 20, 0.1);
    ASSERT_EQ(p->chance->allowed, 2);
    const Best truth = bruteForce(p);
    const PlanResult exact = plan("exact", p);
    ASSERT_EQ(exact.has_solution, truth.found);
    if (!truth.found) continue;
    ++compared;
    EXPECT_EQ(exact.status, PlanStatus::Optimal);
    EXPECT_DOUBLE_EQ(exact.best_reward, truth.score.reward);
    EXPECT_EQ(exact.best.failures, truth.score.failures);
    EXPECT_DOUBLE_EQ(exact.best.margin, truth.score.margin);
    const PlanResult safe = plan("bt-safe", p);
    EXPECT_DOUBLE_EQ(safe.best_reward, truth.score.reward);
    EXPECT_EQ(safe.best.failures, truth.score.failures);
    EXPECT_LE(exact.counters.legs, safe.counters.legs);
  }
  EXPECT_GE(compared, 4);
}

TEST(SampledPlanning, ResultsDoNotDependOnTheThreadCount) {
  const Scenario s = test::uncertainPaper10();
  for (const char* name : {"exact", "beam"}) {
    const PlanResult one = plan(name, risky(s, test::mildUncertainty(), 30, 0.05, 1));
    const PlanResult two = plan(name, risky(s, test::mildUncertainty(), 30, 0.05, 2));
    EXPECT_EQ(one.best_route, two.best_route) << name;
    EXPECT_EQ(one.best.failures, two.best.failures) << name;
    EXPECT_EQ(one.counters.calls, two.counters.calls) << name;
    EXPECT_EQ(one.counters.legs, two.counters.legs) << name;
  }
}

TEST(SampledPlanning, OnPaper10TheRiskAwareOptimumHoldsTheChanceConstraint) {
  const auto p = risky(test::uncertainPaper10(), test::mildUncertainty(), 60, 0.05);
  const PlanResult exact = plan("exact", p);
  ASSERT_TRUE(exact.has_solution);
  EXPECT_EQ(exact.status, PlanStatus::Optimal);
  EXPECT_LE(exact.best.failures, p->chance->allowed);
  EXPECT_NE(exact.best_route, (std::vector<int>{7, 8, 4, 9, 1}));  // fails on too many samples
  SampledEvaluator ev(p);
  EXPECT_GT(ev.evaluate({7, 8, 4, 9, 1}).failures, p->chance->allowed);
  const PlanResult beam = plan("beam", p);
  EXPECT_DOUBLE_EQ(beam.best_reward, exact.best_reward);
  EXPECT_LE(beam.best.failures, p->chance->allowed);
  const PlanResult pf = plan("pf", p);
  if (pf.has_solution) {
    EXPECT_LE(pf.best.failures, p->chance->allowed);
  }
  EXPECT_LE(pf.best_reward, exact.best_reward);
}

}  // namespace pdm
