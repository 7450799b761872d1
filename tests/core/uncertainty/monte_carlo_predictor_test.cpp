// SPDX-License-Identifier: GPL-3.0-or-later
// Monte-Carlo and unscented prediction (docs/uncertainty.md section 4): zero uncertainty is the deterministic
// flight, the result does not depend on the thread count or the run, the planners' sampled evaluator counts
// the same failures on the same samples (common random numbers), failed samples stay in the statistics, and
// the unscented transform agrees with Monte Carlo on a mild case.
#include "uncertainty/monte_carlo_predictor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mission/route_evaluator.h"
#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty/sampled_evaluator.h"
#include "uncertainty/unscented_predictor.h"
#include "uncertainty_test_support.h"

namespace pdm {
namespace {

const std::vector<int> kPredictorRoute{4, 8, 9, 7, 1};       // paper-10's optimum with the most margin (60.7 C)
const std::vector<int> kEdgeRoute{7, 8, 4, 9, 1};   // the same reward at 69.95 C

MonteCarloOptions options(int samples, int threads, bool curves = false) {
  MonteCarloOptions o;
  o.samples = samples;
  o.seed = 11;
  o.threads = threads;
  o.curves = curves;
  return o;
}

void expectSameSummary(const PredictionSummary& a, const PredictionSummary& b) {
  EXPECT_EQ(a.failures, b.failures);
  EXPECT_EQ(a.failure_reasons, b.failure_reasons);
  EXPECT_EQ(a.reward.mean, b.reward.mean);
  EXPECT_EQ(a.soc_end.p5, b.soc_end.p5);
  EXPECT_EQ(a.max_motor_temp_c.p95, b.max_motor_temp_c.p95);
  EXPECT_EQ(a.duration_s.p50, b.duration_s.p50);
  EXPECT_EQ(a.margin.mean, b.margin.mean);
}

}  // namespace

TEST(MonteCarloPredictor, ZeroUncertaintyIsTheDeterministicFlightExactly) {
  const auto problem = buildReplanningProblem(test::uncertainPaper10(UncertaintySettings{}));
  RouteEvaluator ev(problem);
  for (const auto& route : {kPredictorRoute, kEdgeRoute, std::vector<int>{3, 4, 5, 6, 1}}) {
    const Evaluation d = ev.evaluate(route);
    const MonteCarloResult r = predictMonteCarlo(problem, UncertaintySettings{}, route, options(4, 1));
    ASSERT_EQ(r.outcomes.size(), 4u);
    for (const SampleOutcome& o : r.outcomes) {
      EXPECT_EQ(o.failed(), !d.feasible);
      EXPECT_EQ(o.duration_s, d.end->t_s);
      EXPECT_EQ(o.soc_end, problem->model->battery().soc(d.end->battery.q_b));
      EXPECT_EQ(o.margin, d.margin);
    }
    EXPECT_EQ(r.summary.p_failure, d.feasible ? 0.0 : 1.0);
  }
}

TEST(MonteCarloPredictor, ResultsDoNotDependOnTheThreadCountOrTheRun) {
  const auto problem = buildReplanningProblem(test::uncertainPaper10());
  const UncertaintySettings u = test::mildUncertainty();
  const MonteCarloResult one = predictMonteCarlo(problem, u, kEdgeRoute, options(60, 1, true));
  const MonteCarloResult two = predictMonteCarlo(problem, u, kEdgeRoute, options(60, 2, true));
  const MonteCarloResult again = predictMonteCarlo(problem, u, kEdgeRoute, options(60, 2, true));
  expectSameSummary(one.summary, two.summary);
  expectSameSummary(two.summary, again.summary);
  ASSERT_TRUE(one.curves && two.curves);
  EXPECT_EQ(one.curves->t_s, two.curves->t_s);
  EXPECT_EQ(one.curves->band(BandQuantity::Motor1Temp).p95, two.curves->band(BandQuantity::Motor1Temp).p95);
  EXPECT_EQ(one.curves->alive_fraction, two.curves->alive_fraction);
  EXPECT_EQ(one.summary.threads, 1);
  EXPECT_EQ(two.summary.threads, 2);
}

TEST(MonteCarloPredictor, ThePlannersSampledEvaluatorCountsTheSameFailures) {
  const auto nominal = buildReplanningProblem(test::uncertainPaper10());
  const UncertaintySettings u = test::mildUncertainty();
  ChanceOptions c;
  c.samples = 80;
  c.seed = 11;
  c.threads = 2;
  const auto risky = chanceConstrainedProblem(nominal, u, c);
  SampledEvaluator ev(risky);
  for (const auto& route : {kPredictorRoute, kEdgeRoute}) {
    const Evaluation e = ev.evaluate(route);
    const MonteCarloResult r = predictMonteCarlo(nominal, u, route, options(80, 1));
    EXPECT_EQ(e.failures, *r.summary.failures);
    EXPECT_EQ(e.samples, 80);
  }
  // The route at the thermal limit fails often; the one with margin rarely.
  const int edge = ev.evaluate(kEdgeRoute).failures, safe = ev.evaluate(kPredictorRoute).failures;
  EXPECT_GT(edge, safe);
}

TEST(MonteCarloPredictor, FailedSamplesStayInTheStatisticsAtTheirFailureValues) {
  const auto problem = buildReplanningProblem(test::uncertainPaper10());
  const MonteCarloResult r = predictMonteCarlo(problem, test::mildUncertainty(), kEdgeRoute, options(80, 2, true));
  ASSERT_GT(*r.summary.failures, 0);
  ASSERT_LT(*r.summary.failures, 80);
  EXPECT_EQ(r.summary.samples, 80);
  EXPECT_EQ(r.outcomes.size(), 80u);
  ASSERT_TRUE(r.summary.failure_time_s);
  int motor = 0;
  for (const SampleOutcome& o : r.outcomes) {
    if (!o.failed()) continue;
    EXPECT_EQ(o.reward, 0.0);  // a mission counts only at home
    EXPECT_GT(o.reward_collected, 0.0);
    EXPECT_LT(o.duration_s, 5000.0);
    if (o.failure == FailureReason::MotorTemperature) ++motor;
  }
  EXPECT_EQ(r.summary.failure_reasons.at("motor_temperature"), motor);
  // The alive fraction falls from 1 to the share that got home.
  const auto& alive = r.curves->alive_fraction;
  EXPECT_DOUBLE_EQ(alive.front(), 1.0);
  EXPECT_NEAR(alive.back(), 1.0 - *r.summary.p_failure, 1e-12);
  for (std::size_t k = 1; k < alive.size(); ++k) EXPECT_LE(alive[k], alive[k - 1]);
  // The reward's mean counts failures as 0.
  EXPECT_NEAR(r.summary.reward.mean, 377.0 * (1.0 - *r.summary.p_failure), 1e-9);
}

TEST(MonteCarloPredictor, UnscentedTransformAgreesWithMonteCarloOnAMildCase) {
  // Mild and nearly linear: the belief's SoC and the battery only, on the route with margin (no failure).
  UncertaintySettings u;
  u.initial_state.soc_sigma = 0.01;
  u.battery.capacity_rel_sigma = 0.02;
  u.motor.heat_transfer_rel_sigma = 0.03;
  const auto problem = buildReplanningProblem(test::uncertainPaper10(u, 0.0));
  const MonteCarloResult mc = predictMonteCarlo(problem, u, kPredictorRoute, options(400, 2));
  UnscentedOptions uo;
  uo.threads = 2;
  const UnscentedResult ut = predictUnscented(problem, u, kPredictorRoute, uo);
  EXPECT_EQ(ut.sigma_points, 7);
  EXPECT_FALSE(ut.summary.failures);
  ASSERT_EQ(*mc.summary.failures, 0);
  // Means agree within Monte-Carlo error: 4 standard errors sd / sqrt(400), sd from MC's own 5-95 % spread
  // (p95 - p5 = 3.29 sd for a near-normal outcome).
  auto check = [](const Summary& m, const Summary& t, const char* what) {
    const double sd = (m.p95 - m.p5) / 3.29;
    EXPECT_NEAR(t.mean, m.mean, 4.0 * sd / 20.0 + 1e-9) << what;
    // Spreads within 20 %: the sd estimate of 400 samples is within ~7 % (1 sd), the rest is the UT's
    // second-order error on a mildly non-linear map.
    EXPECT_NEAR(t.p95 - t.p5, m.p95 - m.p5, 0.2 * (m.p95 - m.p5) + 1e-9) << what;
  };
  check(mc.summary.soc_end, ut.summary.soc_end, "soc_end");
  check(mc.summary.max_motor_temp_c, ut.summary.max_motor_temp_c, "max_motor_temp_c");
}

}  // namespace pdm
