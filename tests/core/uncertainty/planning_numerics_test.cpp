// SPDX-License-Identifier: GPL-3.0-or-later
// The planning samples' numerics (docs/simulator.md#numerics, docs/uncertainty.md section 5): off the
// reference path the integrator is RODAS3 (sim/rosenbrock_integrator.h) instead of CVODE, and its internal
// step may reach kPlanningMaxStep_s instead of the output interval dt_s. The step choices change, the
// tolerances do not: every sample keeps its failure, the continuous figures stay within the integrators'
// tolerances of a reference 10^4 times tighter (calm and noisy samples), and the integrator takes fewer
// steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty/monte_carlo_predictor.h"
#include "uncertainty/sampled_evaluator.h"
#include "uncertainty_test_support.h"

namespace pdm {
namespace {

// The chance-constrained problem of the preset on `k` samples (the new path), and the same problem with
// the samples' step capped at dt_s again (today's numerics of the step, everything else the new path's).
std::pair<std::shared_ptr<const ReplanningProblem>, std::shared_ptr<const ReplanningProblem>> longAndCapped(
    int k) {
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  ChanceOptions c;
  c.samples = k;
  c.risk = 0.05;
  c.seed = s.simulation.seed;
  c.threads = 2;
  const auto fresh = chanceConstrainedProblem(buildReplanningProblem(s), *s.uncertainty, c);
  auto capped = std::make_shared<ReplanningProblem>(*fresh);
  auto constraint = std::make_shared<ChanceConstraint>(*fresh->chance);
  for (auto& sample : constraint->samples) {
    auto q = std::make_shared<ReplanningProblem>(*sample);
    q->sim_options.max_step_s = 0.0;
    sample = q;
  }
  capped->chance = constraint;
  return {fresh, capped};
}

}  // namespace

TEST(PlanningNumerics, LongerStepsKeepEverySamplesFailureAndTheSimulatorsAccuracy) {
  // Monte Carlo of four routes on 40 samples with the step capped at dt_s (today), with longer steps, and
  // with the step capped at dt_s and tolerances 10^4 times tighter (the reference). Failures, the discrete
  // answer, must be today's on every sample. Both runs hold the same local tolerances, not the same global
  // error: against the reference, the longer steps may lose at most one local tolerance of accuracy on
  // today's worst error (rtol of the charge and of the flight time, temperature_tolerance_k).
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  const auto capped = buildReplanningProblem(s);
  const auto longer = withPlanningNumerics(*capped);
  ASSERT_GT(longer->sim_options.max_step_s, capped->sim_options.dt_s);
  const std::shared_ptr<const ReplanningProblem> tight = test::withTighterTolerances(*capped);
  MonteCarloOptions o;
  o.samples = 40;
  o.seed = 3;
  int failures = 0;
  double longest_s = 0.0;
  double soc[2] = {0.0, 0.0}, temp[2] = {0.0, 0.0}, time[2] = {0.0, 0.0};  // today, longer: worst errors
  for (const std::vector<int>& route : {std::vector<int>{4, 8, 9, 7, 1}, std::vector<int>{7, 8, 4, 9, 1},
                                        std::vector<int>{3, 4, 5, 6, 1}, std::vector<int>{9, 10, 5, 1}}) {
    const MonteCarloResult today = predictMonteCarlo(capped, *s.uncertainty, route, o);
    const MonteCarloResult fresh = predictMonteCarlo(longer, *s.uncertainty, route, o);
    const MonteCarloResult ref = predictMonteCarlo(tight, *s.uncertainty, route, o);
    ASSERT_EQ(today.outcomes.size(), fresh.outcomes.size());
    ASSERT_EQ(ref.outcomes.size(), fresh.outcomes.size());
    for (std::size_t i = 0; i < ref.outcomes.size(); ++i) {
      const SampleOutcome& r = ref.outcomes[i];
      const SampleOutcome& y = fresh.outcomes[i];
      EXPECT_EQ(y.failure, today.outcomes[i].failure) << "sample " << i;
      if (y.failure != r.failure) continue;  // a knife edge for the reference: no figures to compare
      longest_s = std::max(longest_s, r.duration_s);
      const SampleOutcome* runs[2] = {&today.outcomes[i], &y};
      for (int k = 0; k < 2; ++k) {
        soc[k] = std::max(soc[k], std::abs(runs[k]->soc_end - r.soc_end));
        temp[k] = std::max(temp[k], std::abs(runs[k]->max_motor_temp_c - r.max_motor_temp_c));
        time[k] = std::max(time[k], std::abs(runs[k]->duration_s - r.duration_s));
      }
      failures += y.failed() ? 1 : 0;
    }
  }
  std::cout << "[ figures  ] against tolerances 1e4 tighter, step up to dt_s / up to "
            << longer->sim_options.max_step_s << " s: worst |SoC| " << soc[0] << " / " << soc[1]
            << ", |hottest motor| K " << temp[0] << " / " << temp[1] << ", |duration| s " << time[0] << " / "
            << time[1] << "\n";
  const double rtol = capped->sim_options.rtol;
  EXPECT_LE(soc[1], soc[0] + rtol);
  EXPECT_LE(temp[1], temp[0] + capped->sim_options.temperature_tolerance_k);
  EXPECT_LE(time[1], time[0] + rtol * longest_s);
  EXPECT_GT(failures, 0);  // some samples fail, so the agreement covers failures too
}

TEST(PlanningNumerics, OnNoisySamplesRodas3IsAsCloseToATightReferenceAsCvode) {
  // Gusts and process noise (40 samples, paper-10's route 4, 8, 9, 7, home): the planning samples'
  // numerics (RODAS3, steps up to 20 s, the noise cells read from its steps' interpolant) against CVODE
  // with the same step and noise scheme, both held against a restart per noise cell with CVODE at
  // tolerances 10^4 tighter. RODAS3 may lose at most one local tolerance on CVODE's worst error, and
  // every sample has the reference's failure, at nearly the same time.
  const UncertaintySettings u = test::roughUncertainty();
  const auto nominal = buildReplanningProblem(test::uncertainPaper10(u));
  const auto rodas = withPlanningNumerics(*nominal);
  ASSERT_EQ(rodas->sim_options.integrator, IntegratorKind::Rosenbrock);
  auto cvode = std::make_shared<ReplanningProblem>(*rodas);
  cvode->sim_options.integrator = IntegratorKind::Cvode;
  auto tight = test::withTighterTolerances(*nominal);
  tight->sim_options.noise = NoiseIntegration::RestartPerCell;
  MonteCarloOptions o;
  o.samples = 40;
  o.seed = 9;
  const std::vector<int> route{4, 8, 9, 7, 1};
  const MonteCarloResult a = predictMonteCarlo(rodas, u, route, o);
  const MonteCarloResult b = predictMonteCarlo(cvode, u, route, o);
  const MonteCarloResult t = predictMonteCarlo(tight, u, route, o);
  double soc[2] = {0.0, 0.0}, temp[2] = {0.0, 0.0}, time[2] = {0.0, 0.0};  // RODAS3, CVODE: worst errors
  double longest_s = 0.0;
  int compared = 0, failed = 0;
  for (std::size_t i = 0; i < t.outcomes.size(); ++i) {
    const SampleOutcome& r = t.outcomes[i];
    EXPECT_EQ(a.outcomes[i].failure, r.failure) << "sample " << i;
    if (r.failed()) {
      ++failed;
      if (a.outcomes[i].failed()) {
        EXPECT_NEAR(a.outcomes[i].failure_time_s, r.failure_time_s, 0.5) << "sample " << i;
      }
      continue;
    }
    if (a.outcomes[i].failed() || b.outcomes[i].failed()) continue;
    ++compared;
    longest_s = std::max(longest_s, r.duration_s);
    const SampleOutcome* runs[2] = {&a.outcomes[i], &b.outcomes[i]};
    for (int k = 0; k < 2; ++k) {
      soc[k] = std::max(soc[k], std::abs(runs[k]->soc_end - r.soc_end));
      temp[k] = std::max(temp[k], std::abs(runs[k]->max_motor_temp_c - r.max_motor_temp_c));
      time[k] = std::max(time[k], std::abs(runs[k]->duration_s - r.duration_s));
    }
  }
  ASSERT_GT(compared, 20);
  std::cout << "[ figures  ] noisy samples against a tight restart per cell, RODAS3 / CVODE: worst |SoC| "
            << soc[0] << " / " << soc[1] << ", |hottest motor| K " << temp[0] << " / " << temp[1]
            << ", |duration| s " << time[0] << " / " << time[1] << "; " << failed << " failed\n";
  const double rtol = nominal->sim_options.rtol;
  EXPECT_LE(soc[0], soc[1] + rtol);
  EXPECT_LE(temp[0], temp[1] + nominal->sim_options.temperature_tolerance_k);
  EXPECT_LE(time[0], time[1] + rtol * longest_s);
}

TEST(PlanningNumerics, BandsWithThePlanningNumericsAreAsCloseToATightReferenceAsCvodes) {
  // The mission loop's deviation band (1 % and 99 % quantiles of 200 samples, recorded every 5 s) with the
  // planning numerics, with CVODE's, and with CVODE at tolerances 10^4 tighter. A quantile of values that
  // each move by at most e moves by at most e, so the bands differ by no more than the samples do. The
  // planning numerics may lose at most one local tolerance on CVODE's worst error against the tight band
  // (rtol of SoC, temperature_tolerance_k, voltage_tolerance_v), and the two bands stay within the default
  // setting's global error (1e-4 of SoC, 0.02 K, 5 mV: docs/simulator.md#numerics).
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  const auto cvode = buildReplanningProblem(s);
  const auto rodas = withPlanningNumerics(*cvode);
  const auto tight = test::withTighterTolerances(*cvode);
  MonteCarloOptions o;
  o.samples = 200;
  o.seed = 5;
  o.stream = SampleStream::Evaluation;
  o.curves = true;
  o.band_quantiles = {0.01, 0.99};
  const std::vector<int> route{4, 8, 9, 7, 1};
  const MonteCarloResult a = predictMonteCarlo(cvode, *s.uncertainty, route, o);
  const MonteCarloResult b = predictMonteCarlo(rodas, *s.uncertainty, route, o);
  const MonteCarloResult t = predictMonteCarlo(tight, *s.uncertainty, route, o);
  ASSERT_TRUE(a.curves && b.curves && t.curves);
  const std::size_t n = std::min({a.curves->t_s.size(), b.curves->t_s.size(), t.curves->t_s.size()});
  ASSERT_GT(n, 100u);
  const SimulatorOptions& so = cvode->sim_options;
  struct Limit {
    BandQuantity q;
    double local, global;
  };
  for (const Limit& l : {Limit{BandQuantity::Soc, so.rtol, 1e-4},
                         Limit{BandQuantity::Motor1Temp, so.temperature_tolerance_k, 0.02},
                         Limit{BandQuantity::Motor2Temp, so.temperature_tolerance_k, 0.02},
                         Limit{BandQuantity::Voltage, so.voltage_tolerance_v, 5e-3}}) {
    double between = 0.0, cvode_error = 0.0, rodas_error = 0.0;
    for (std::size_t j = 0; j < 2; ++j) {
      const auto& qa = a.curves->band(l.q).quantiles[j];
      const auto& qb = b.curves->band(l.q).quantiles[j];
      const auto& qt = t.curves->band(l.q).quantiles[j];
      for (std::size_t k = 0; k < n; ++k) {
        between = std::max(between, std::abs(qa[k] - qb[k]));
        cvode_error = std::max(cvode_error, std::abs(qa[k] - qt[k]));
        rodas_error = std::max(rodas_error, std::abs(qb[k] - qt[k]));
      }
    }
    EXPECT_LE(rodas_error, cvode_error + l.local) << bandQuantityName(l.q);
    EXPECT_LT(between, l.global) << bandQuantityName(l.q);
    std::cout << "[ figures  ] band " << bandQuantityName(l.q) << ": worst |planning - CVODE| " << between
              << "; against the tight band: CVODE " << cvode_error << ", planning numerics " << rodas_error
              << "\n";
  }
  for (std::size_t i = 0; i < a.outcomes.size(); ++i)
    EXPECT_EQ(a.outcomes[i].failure, b.outcomes[i].failure) << "sample " << i;
}

TEST(PlanningNumerics, EveryShortPathFailsOnTheSameSamplesInFewerSteps) {
  // Every path of up to two waypoints, with and without the way home, fully evaluated on 40 planning
  // samples with each step cap: the same failed samples, exactly, and fewer integrator steps.
  const auto [fresh, capped] = longAndCapped(40);
  SampledEvaluator a(capped), b(fresh);
  int failing = 0;
  for (int first : fresh->candidates) {
    for (int second : fresh->candidates) {
      std::vector<int> path{first};
      if (second != first) path.push_back(second);
      for (bool home : {false, true}) {
        if (home) path.push_back(fresh->home_id);
        const Evaluation x = home ? a.evaluate(path) : a.evaluatePrefix(path);
        const Evaluation y = home ? b.evaluate(path) : b.evaluatePrefix(path);
        ASSERT_TRUE(x.sample_ends && y.sample_ends);
        EXPECT_EQ(x.sample_ends->failed, y.sample_ends->failed);
        EXPECT_EQ(x.feasible, y.feasible);
        failing += x.failures > 0 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(failing, 0);
  EXPECT_EQ(a.counters().legs, b.counters().legs);
  EXPECT_LT(b.counters().integrator_steps, a.counters().integrator_steps);
  std::cout << "[ figures  ] integrator steps, step up to dt_s: " << a.counters().integrator_steps
            << ", longer: " << b.counters().integrator_steps << "\n";
}

}  // namespace pdm
