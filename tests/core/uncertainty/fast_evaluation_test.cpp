// SPDX-License-Identifier: GPL-3.0-or-later
// The new evaluation path (issue 21, docs/uncertainty.md section 5) gives today's answers: early rejection
// gives every path the verdict of a full evaluation (and a feasible path every figure of it) while flying
// fewer legs, the same legs for any thread count; beam and exact find the same routes, rewards and failure
// counts with the new path as with today's (the reference evaluation and numerics) on the same samples, on 1
// and 2 threads alike; and on calm samples (no gusts, no process noise) every path has today's failure
// count and fails on the same samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "planning/planner_registry.h"
#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty/monte_carlo_predictor.h"
#include "uncertainty/sampled_evaluator.h"
#include "uncertainty_test_support.h"

namespace pdm {
namespace {

std::shared_ptr<const ReplanningProblem> chance(const Scenario& s, int k, int threads, bool reference) {
  ChanceOptions c;
  c.samples = k;
  c.risk = 0.05;
  c.seed = s.simulation.seed;
  c.threads = threads;
  c.reference = reference;
  return chanceConstrainedProblem(buildReplanningProblem(s), *s.uncertainty, c);
}

Scenario withPreset(const std::string& name) {
  const Scenario preset = test::bundledScenario("paper-10wp-uncertain");
  Scenario s = test::bundledScenario(name);
  s.environment = preset.environment;
  s.uncertainty = preset.uncertainty;
  return s;
}

// The margin of `route` on the reference path's samples with every tolerance 10^4 times tighter: the
// margins of the two paths are held against it.
double tightMargin(const Scenario& s, int k, const std::vector<int>& route) {
  const auto reference = chance(s, k, 2, true);
  auto tight = std::make_shared<ReplanningProblem>(*reference);
  auto constraint = std::make_shared<ChanceConstraint>(*reference->chance);
  for (auto& sample : constraint->samples) sample = test::withTighterTolerances(*sample);
  tight->chance = constraint;
  SampledEvaluator evaluator(tight);
  return evaluator.evaluate(route).margin;
}

// Every prefix of up to two waypoints, and each with home appended, in a fixed order.
std::vector<std::pair<std::vector<int>, bool>> shortPaths(const ReplanningProblem& p) {
  std::vector<std::pair<std::vector<int>, bool>> out;
  for (int a : p.candidates) {
    out.push_back({{a}, true});
    out.push_back({{a, p.home_id}, false});
    for (int b : p.candidates) {
      if (b == a) continue;
      out.push_back({{a, b}, true});
      out.push_back({{a, b, p.home_id}, false});
    }
  }
  return out;
}

// Whether every sample of the chance constraint is calm: no gusts and no process noise, so that the new
// path differs from today's only in the turn solver (the noise is what the closed form changes).
bool calmSamples(const ReplanningProblem& p) {
  for (const auto& sample : p.chance->samples)
    if (sample->disturbance && (sample->disturbance->hasGusts() || sample->disturbance->hasNoise()))
      return false;
  return true;
}

PlanResult solve(const std::string& planner, const std::shared_ptr<const ReplanningProblem>& p) {
  const PlannerRegistry registry = makePlannerRegistry();
  return registry.create(planner, registry.paramsFor(planner))->solve(p, {}, nullptr);
}

}  // namespace

TEST(FastEvaluation, EarlyRejectionKeepsEveryVerdictAndEveryFigureOfAFeasiblePath) {
  const auto p = chance(test::uncertainPaper10(), 40, 2, false);
  SampledEvaluator verdict(p), full(p);
  int rejected = 0, feasible = 0;
  for (const auto& [path, prefix] : shortPaths(*p)) {
    const auto need = SampledEvaluator::Need::Verdict;
    const Evaluation v = prefix ? verdict.evaluatePrefix(path, need) : verdict.evaluate(path, need);
    const Evaluation f = prefix ? full.evaluatePrefix(path) : full.evaluate(path);
    ASSERT_EQ(v.feasible, f.feasible);
    if (f.feasible) {
      ++feasible;
      EXPECT_EQ(v.failures, f.failures);
      EXPECT_EQ(v.reward, f.reward);
      EXPECT_EQ(v.margin, f.margin);
      EXPECT_EQ(v.margin_bound, f.margin_bound);
      EXPECT_EQ(v.energy_index_end, f.energy_index_end);
      ASSERT_TRUE(v.sample_ends);
      EXPECT_EQ(v.sample_ends->failed, f.sample_ends->failed);
    } else {
      ++rejected;
      EXPECT_GT(v.failures, p->chance->allowed);
      EXPECT_LE(v.failures, f.failures);  // a lower bound of the full count
    }
  }
  EXPECT_GT(rejected, 10);
  EXPECT_GT(feasible, 10);
  EXPECT_EQ(verdict.counters().calls, full.counters().calls);
  EXPECT_EQ(verdict.counters().legs_uncached, full.counters().legs_uncached);
  EXPECT_LT(verdict.counters().legs, full.counters().legs);
}

TEST(FastEvaluation, TheLegsRejectionFliesDoNotDependOnTheThreadCount) {
  SampledEvaluator one(chance(test::uncertainPaper10(), 40, 1, false));
  SampledEvaluator two(chance(test::uncertainPaper10(), 40, 2, false));
  for (const auto& [path, prefix] : shortPaths(one.problem())) {
    const auto need = SampledEvaluator::Need::Verdict;
    const Evaluation a = prefix ? one.evaluatePrefix(path, need) : one.evaluate(path, need);
    const Evaluation b = prefix ? two.evaluatePrefix(path, need) : two.evaluate(path, need);
    ASSERT_EQ(a.feasible, b.feasible);
    ASSERT_EQ(a.failures, b.failures);
    ASSERT_EQ(one.counters().legs, two.counters().legs);
  }
}

TEST(FastEvaluation, BeamAndExactFindTodaysRoutesRewardsAndFailures) {
  struct Case {
    Scenario scenario;
    int samples;
  };
  const Case cases[] = {{test::bundledScenario("paper-10wp-uncertain"), 100},
                        {withPreset("random-15wp-s1"), 40}};
  for (const Case& c : cases) {
    for (const char* planner : {"beam", "exact"}) {
      SCOPED_TRACE(c.scenario.name + " " + planner);
      const auto today_problem = chance(c.scenario, c.samples, 2, true);
      const auto fresh_problem = chance(c.scenario, c.samples, 2, false);
      // The preset's samples are calm: this is the issue's "on calm samples the same routes and failure
      // counts as today", asserted exactly (routes, rewards, failures, status, calls).
      ASSERT_TRUE(calmSamples(*today_problem));
      ASSERT_TRUE(calmSamples(*fresh_problem));
      const PlanResult today = solve(planner, today_problem);
      const PlanResult fresh = solve(planner, fresh_problem);
      ASSERT_TRUE(today.has_solution);
      EXPECT_EQ(fresh.status, today.status);
      EXPECT_EQ(fresh.best_route, today.best_route);
      EXPECT_EQ(fresh.best_reward, today.best_reward);
      EXPECT_EQ(fresh.best.failures, today.best.failures);
      // The margin is continuous, and the two paths integrate it differently (today CVODE with its step
      // capped at dt_s, the new path RODAS3 with longer steps; the turn solvers agree to 1e-9 rad). Each
      // integrator holds the same local tolerances, not the same global error, so the new path's margin
      // is held against the margin with tolerances 10^4 tighter: it may lose at most one local tolerance
      // on today's error (rtol, 1e-5 here; the margin is a ratio of indices of at most 1, so rtol bounds
      // it absolutely too).
      const double rtol = fresh_problem->sim_options.rtol;
      const double tight = tightMargin(c.scenario, c.samples, today.best_route);
      EXPECT_LE(std::abs(fresh.best.margin - tight), std::abs(today.best.margin - tight) + rtol);
      std::cout << "[ figures  ] " << c.scenario.name << " " << planner << ": margin today "
                << today.best.margin << ", new " << fresh.best.margin << ", tolerances 1e4 tighter " << tight
                << "\n";
      // Not the same calls: the new path bounds a node's first legs from its point (docs/uncertainty.md
      // section 5), looser, so the search may try other completions on its way to the same answer.
      std::cout << "[ figures  ] calls today " << today.counters.calls << ", new " << fresh.counters.calls
                << "\n";
      EXPECT_LT(fresh.counters.legs, today.counters.legs);
      // The new path on one thread: the same answer and the same legs flown.
      const PlanResult single = solve(planner, chance(c.scenario, c.samples, 1, false));
      EXPECT_EQ(single.best_route, fresh.best_route);
      EXPECT_EQ(single.best_reward, fresh.best_reward);
      EXPECT_EQ(single.best.failures, fresh.best.failures);
      EXPECT_EQ(single.counters.calls, fresh.counters.calls);
      EXPECT_EQ(single.counters.legs, fresh.counters.legs);
    }
  }
}

TEST(FastEvaluation, OnCalmSamplesEveryPathHasTodaysVerdictAndFailureCount) {
  // Every short path and prefix, fully evaluated on today's path (reference evaluation and numerics) and on
  // the new one, on the same calm samples: the same failure count and the same failed samples, exactly;
  // and the new path's early-rejection verdict is today's verdict.
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  const auto today_problem = chance(s, 60, 2, true);
  const auto fresh_problem = chance(s, 60, 2, false);
  ASSERT_TRUE(calmSamples(*today_problem));
  SampledEvaluator today(today_problem), fresh(fresh_problem), verdict(fresh_problem);
  int failing = 0, feasible = 0;
  for (const auto& [path, prefix] : shortPaths(*today_problem)) {
    const Evaluation a = prefix ? today.evaluatePrefix(path) : today.evaluate(path);
    const Evaluation b = prefix ? fresh.evaluatePrefix(path) : fresh.evaluate(path);
    const auto need = SampledEvaluator::Need::Verdict;
    const Evaluation v = prefix ? verdict.evaluatePrefix(path, need) : verdict.evaluate(path, need);
    ASSERT_EQ(b.feasible, a.feasible);
    ASSERT_EQ(v.feasible, a.feasible);
    EXPECT_EQ(b.failures, a.failures);
    EXPECT_EQ(b.reward, a.reward);
    ASSERT_TRUE(a.sample_ends && b.sample_ends);
    EXPECT_EQ(b.sample_ends->failed, a.sample_ends->failed);
    failing += a.failures > 0 ? 1 : 0;
    feasible += a.feasible ? 1 : 0;
  }
  EXPECT_GT(failing, 0);  // the agreement covers failed samples
  EXPECT_GT(feasible, 0);
}

TEST(FastEvaluation, OnCalmSamplesEveryRouteFailsOnTheSameSamplesAsToday) {
  // Calm: the preset has no gusts and no process noise (only its parameters and mean wind are uncertain),
  // so the two paths differ only in the turn solver. The roll-outs agree to 1e-9 rad (wind_turn_test), but
  // CVODE's discrete choices (step sizes, order, error-test failures) can flip under any perturbation of a
  // segment's length, after which the two solutions differ by up to the integrator's own tolerance: rtol
  // 1e-5 of the charge (SoC within 1e-5) and of the flight time, and temperature_tolerance_k (1 mK, the
  // temperatures' atol) per step. Failures, the discrete answer, must be the same on every sample.
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  ASSERT_EQ(s.uncertainty->wind.gust_sigma_mps, 0.0);
  ASSERT_EQ(s.uncertainty->process_noise.soc_per_sqrt_s, 0.0);
  ASSERT_EQ(s.uncertainty->process_noise.temp_c_per_sqrt_s, 0.0);
  const auto nominal = buildReplanningProblem(s);
  const auto reference = withReferenceNumerics(*nominal);
  const double rtol = nominal->sim_options.rtol, temp_tol_k = nominal->sim_options.temperature_tolerance_k;
  MonteCarloOptions o;
  o.samples = 60;
  o.seed = 3;
  int failures = 0;
  double worst_soc = 0.0, worst_temp = 0.0, worst_time = 0.0;
  for (const std::vector<int>& route : {std::vector<int>{4, 8, 9, 7, 1}, std::vector<int>{7, 8, 4, 9, 1},
                                        std::vector<int>{3, 4, 5, 6, 1}, std::vector<int>{9, 10, 5, 1}}) {
    const MonteCarloResult a = predictMonteCarlo(reference, *s.uncertainty, route, o);
    const MonteCarloResult b = predictMonteCarlo(nominal, *s.uncertainty, route, o);
    ASSERT_EQ(a.outcomes.size(), b.outcomes.size());
    for (std::size_t i = 0; i < a.outcomes.size(); ++i) {
      EXPECT_EQ(a.outcomes[i].failure, b.outcomes[i].failure) << "sample " << i;
      EXPECT_NEAR(a.outcomes[i].soc_end, b.outcomes[i].soc_end, rtol) << "sample " << i;
      EXPECT_NEAR(a.outcomes[i].max_motor_temp_c, b.outcomes[i].max_motor_temp_c, temp_tol_k)
          << "sample " << i;
      EXPECT_NEAR(a.outcomes[i].duration_s, b.outcomes[i].duration_s, rtol * a.outcomes[i].duration_s)
          << "sample " << i;
      worst_soc = std::max(worst_soc, std::abs(a.outcomes[i].soc_end - b.outcomes[i].soc_end));
      worst_temp =
          std::max(worst_temp, std::abs(a.outcomes[i].max_motor_temp_c - b.outcomes[i].max_motor_temp_c));
      worst_time = std::max(worst_time, std::abs(a.outcomes[i].duration_s - b.outcomes[i].duration_s));
      failures += a.outcomes[i].failed() ? 1 : 0;
    }
  }
  std::cout << "[ figures  ] calm, today vs new: worst |SoC| " << worst_soc << ", |hottest motor| K "
            << worst_temp << ", |duration| s " << worst_time << "\n";
  EXPECT_GT(failures, 0);  // some samples fail, so the agreement covers failures too
}

// Where a route may end at a rally point too (ReplanningProblem::terminals) and a fence is kept: every path
// ending at any terminal, and a path that goes on after landing at a rally point (never a route), has the
// verdict of its full evaluation under early rejection, and a feasible one every figure of it.
TEST(FastEvaluation, EarlyRejectionKeepsTheVerdictOfPathsEndingAtAnyTerminal) {
  int rally_feasible = 0;
  for (const char* name : {"paper-10wp-fenced", "paper-10wp-severe-field"}) {
    SCOPED_TRACE(name);
    const auto p = chance(withPreset(name), 20, 2, false);
    ASSERT_GT(p->terminals.size(), 1u);
    SampledEvaluator verdict(p), full(p);
    std::vector<std::vector<int>> paths;
    for (int a : p->candidates) {
      for (int t : p->terminals) paths.push_back({a, t});
      for (std::size_t t = 1; t < p->terminals.size(); ++t) paths.push_back({p->terminals[t], a, p->home_id});
    }
    for (const auto& path : paths) {
      const Evaluation v = verdict.evaluate(path, SampledEvaluator::Need::Verdict);
      const Evaluation f = full.evaluate(path);
      ASSERT_EQ(v.feasible, f.feasible);
      if (f.feasible) {
        EXPECT_EQ(v.failures, f.failures);
        EXPECT_EQ(v.reward, f.reward);
        EXPECT_EQ(v.margin, f.margin);
        rally_feasible += path.back() != p->home_id ? 1 : 0;
      } else {
        EXPECT_GT(v.failures, p->chance->allowed);
        EXPECT_LE(v.failures, f.failures);
      }
      if (p->isTerminal(path.front())) {
        EXPECT_FALSE(f.feasible);  // landed, then went on: never a route
      }
    }
  }
  EXPECT_GT(rally_feasible, 0);  // some routes do end at a rally point
}

// With a fence and a rally point (and, severe, a fault that leaves the field as the only way down), the new
// path's beam and exact find today's routes, rewards and failure counts, each ending at a terminal.
TEST(FastEvaluation, WithFencesAndRallyPointsBeamAndExactFindTodaysRoutes) {
  for (const char* name : {"paper-10wp-fenced", "paper-10wp-severe-field"}) {
    const Scenario s = withPreset(name);
    const auto today_problem = chance(s, 30, 2, true);
    const auto fresh_problem = chance(s, 30, 2, false);
    ASSERT_TRUE(calmSamples(*today_problem));
    for (const char* planner : {"beam", "exact"}) {
      SCOPED_TRACE(std::string(name) + " " + planner);
      const PlanResult today = solve(planner, today_problem);
      const PlanResult fresh = solve(planner, fresh_problem);
      ASSERT_EQ(fresh.has_solution, today.has_solution);
      EXPECT_EQ(fresh.status, today.status);
      EXPECT_EQ(fresh.best_route, today.best_route);
      EXPECT_EQ(fresh.best_reward, today.best_reward);
      EXPECT_EQ(fresh.best.failures, today.best.failures);
      // The calls may differ (the new path's first-leg bounds are looser: docs/uncertainty.md section 5).
      if (fresh.has_solution) {
        EXPECT_TRUE(fresh_problem->isTerminal(fresh.best_route.back()));
      }
      std::cout << "[ figures  ] " << name << " " << planner << ": "
                << (fresh.has_solution ? "route ending at " + std::to_string(fresh.best_route.back())
                                       : std::string("no route"))
                << ", failures " << fresh.best.failures << ", legs today " << today.counters.legs << ", new "
                << fresh.counters.legs << ", calls today " << today.counters.calls << ", new "
                << fresh.counters.calls << "\n";
    }
  }
}

}  // namespace pdm
