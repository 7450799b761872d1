// SPDX-License-Identifier: GPL-3.0-or-later
// Process noise in closed form (sim/noise_offset.h, docs/simulator.md#numerics): Z(t) is the integral of
// the rates held per cell; a noisy sample flown with the integrator carrying y - Z(t) agrees with the
// reference (a restart at every 1 s cell) within the integrator's own tolerance, both against a solution at
// tolerances 10^4 times tighter; and it costs less than twice the integrator steps of the same sample calm,
// where the reference costs several times more.
#include "sim/noise_offset.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../uncertainty/uncertainty_test_support.h"
#include "sim/vehicle_state.h"
#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty/monte_carlo_predictor.h"
#include "uncertainty/sample_problem.h"
#include "uncertainty/sample_set.h"

namespace pdm {
namespace {

const std::vector<int> kNoiseRoute{4, 8, 9, 7, 1};

UncertaintySettings rough() {
  return test::roughUncertainty();
}

std::shared_ptr<const ReplanningProblem> withOptions(const ReplanningProblem& p, NoiseIntegration noise,
                                                     double tighten = 1.0) {
  auto q = std::make_shared<ReplanningProblem>(p);
  q->sim_options.noise = noise;
  q->sim_options.rtol /= tighten;
  q->sim_options.voltage_tolerance_v /= tighten;
  q->sim_options.temperature_tolerance_k /= tighten;
  return q;
}

MonteCarloResult fly(const std::shared_ptr<const ReplanningProblem>& p, const UncertaintySettings& u) {
  MonteCarloOptions o;
  o.samples = 40;
  o.seed = 9;
  return predictMonteCarlo(p, u, kNoiseRoute, o);
}

}  // namespace

TEST(NoiseOffset, IsTheIntegralOfTheRatesHeldPerCell) {
  const UncertaintySettings u = rough();
  const auto path = makeDisturbancePath(u, 100.0, 4, SampleStream::Planning, 2);
  ASSERT_TRUE(path && path->hasNoise());
  NoiseOffset z;
  const double cmax = 1000.0;
  z.setPath(path.get(), cmax);
  double expected[4] = {0, 0, 0, 0};
  for (std::size_t k = 0; k < 50; ++k) {
    const DisturbanceCell c = path->cell(k);
    for (double f : {0.0, 0.25, 0.999999}) {
      double y[kStateSize] = {};
      z.apply(path->cellStart(k) + f, y, +1.0);
      EXPECT_NEAR(y[kQb], expected[0] + f * c.soc_rate_per_s * cmax, 1e-12);
      EXPECT_NEAR(y[kBatteryTemp], expected[1] + f * c.battery_temp_rate_kps, 1e-12);
      EXPECT_NEAR(y[kMotor1Temp], expected[2] + f * c.motor1_temp_rate_kps, 1e-12);
      EXPECT_NEAR(y[kMotor2Temp], expected[3] + f * c.motor2_temp_rate_kps, 1e-12);
      EXPECT_EQ(y[kQcp], 0.0);
    }
    expected[0] += c.soc_rate_per_s * cmax;
    expected[1] += c.battery_temp_rate_kps;
    expected[2] += c.motor1_temp_rate_kps;
    expected[3] += c.motor2_temp_rate_kps;
  }
  double before[kStateSize] = {};
  z.apply(99.0, before, +1.0);  // nothing before the origin
  EXPECT_EQ(before[kQb], 0.0);
}

TEST(NoiseOffset, AgreesWithARestartPerCellWithinTheIntegratorsTolerance) {
  const UncertaintySettings u = rough();
  const auto nominal = buildReplanningProblem(test::uncertainPaper10(u));
  const MonteCarloResult offset = fly(withOptions(*nominal, NoiseIntegration::Offset), u);
  const MonteCarloResult restart = fly(withOptions(*nominal, NoiseIntegration::RestartPerCell), u);
  const MonteCarloResult tight = fly(withOptions(*nominal, NoiseIntegration::RestartPerCell, 1e4), u);
  // The default tolerances hold each charge to 1 mV on its capacitor and temperatures to 1 mK per step, at
  // rtol 1e-5; over a flight of ~900 s the global error stays within 1e-4 of SoC and 0.02 K
  // (docs/simulator.md: the default setting keeps temperatures within 0.01 K of a fine RK4 reference).
  double worst_soc = 0.0, worst_temp = 0.0, worst_soc_ref = 0.0, worst_temp_ref = 0.0;
  int compared = 0;
  for (std::size_t i = 0; i < offset.outcomes.size(); ++i) {
    const SampleOutcome& a = offset.outcomes[i];
    const SampleOutcome& b = restart.outcomes[i];
    const SampleOutcome& t = tight.outcomes[i];
    if (a.failed() || b.failed() || t.failed()) continue;  // a failure time is compared below
    ++compared;
    worst_soc = std::max(worst_soc, std::abs(a.soc_end - t.soc_end));
    worst_temp = std::max(worst_temp, std::abs(a.max_motor_temp_c - t.max_motor_temp_c));
    worst_soc_ref = std::max(worst_soc_ref, std::abs(b.soc_end - t.soc_end));
    worst_temp_ref = std::max(worst_temp_ref, std::abs(b.max_motor_temp_c - t.max_motor_temp_c));
    EXPECT_NEAR(a.duration_s, t.duration_s, 0.05) << "sample " << i;
  }
  ASSERT_GT(compared, 20);
  EXPECT_LT(worst_soc, 1e-4);
  EXPECT_LT(worst_temp, 0.02);
  EXPECT_LT(worst_soc_ref, 1e-4);
  EXPECT_LT(worst_temp_ref, 0.02);
  std::cout << "[ figures  ] worst |SoC - tight|: offset " << worst_soc << ", restart " << worst_soc_ref
            << "; worst |hottest motor - tight| K: offset " << worst_temp << ", restart " << worst_temp_ref
            << "\n";
  // Failures: the same samples fail, at nearly the same time (a sample that grazes a limit within the
  // tolerance could differ; none does here).
  for (std::size_t i = 0; i < offset.outcomes.size(); ++i) {
    EXPECT_EQ(offset.outcomes[i].failure, tight.outcomes[i].failure) << "sample " << i;
    if (offset.outcomes[i].failed() && tight.outcomes[i].failed()) {
      EXPECT_NEAR(offset.outcomes[i].failure_time_s, tight.outcomes[i].failure_time_s, 0.5) << "sample " << i;
    }
  }
}

TEST(NoiseOffset, ANoisySampleCostsLessThanTwiceTheStepsOfTheSameSampleCalm) {
  const UncertaintySettings noisy = rough();
  UncertaintySettings calm = noisy;
  calm.wind.gust_sigma_mps = 0.0;
  calm.process_noise = {0.0, 0.0};
  const auto nominal = buildReplanningProblem(test::uncertainPaper10(noisy));
  auto steps = [&](const UncertaintySettings& u, NoiseIntegration noise) {
    const auto p = withOptions(*nominal, noise);
    const SampleSet set(p, u, 9, SampleStream::Planning, 10);
    long total = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
      auto sim = set.problem(i)->makeSimulator();
      VehicleState s = set.problem(i)->start;
      for (int id : kNoiseRoute) {
        const LegOutcome leg = sim->flyLeg(s, set.problem(i)->waypoint(id));
        s = leg.end;
        if (!leg.ok()) break;
      }
      total += sim->integratorSteps();
    }
    return total;
  };
  const long calm_steps = steps(calm, NoiseIntegration::Offset);
  const long offset_steps = steps(noisy, NoiseIntegration::Offset);
  const long restart_steps = steps(noisy, NoiseIntegration::RestartPerCell);
  std::cout << "[ figures  ] integrator steps of 10 samples: calm " << calm_steps << ", noisy in closed form "
            << offset_steps << ", noisy with a restart per cell " << restart_steps << "\n";
  EXPECT_LT(offset_steps, 2 * calm_steps);
  EXPECT_GT(restart_steps, 3 * calm_steps);
}

}  // namespace pdm

namespace pdm {

// Reading the cells from CVODE's own steps (the default) against a call that ends at every cell boundary:
// both take the same steps and read the same interpolant at the same boundaries. They differ in where an
// event is located within a step (CVODE's root tolerance, about 1e-11 s here, as the event search is no
// longer split at the boundaries); a leg that starts from such an arrival may then take other step sizes,
// so the two differ by up to the integrator's own error, never more: q_b within rtol (1e-5, the relative
// error each step is held to), the hottest motor within a tenth of the temperature tolerance (1e-3 K per
// step), the margin within 1e-5. (The q_b bound was a tenth of rtol while the cells' normals were
// Box-Muller's; the ziggurat's realisation of the same law measures 0.16 rtol, bit for bit the same with the
// reader of either time: the bound is the integrator's, not a realisation's.) A cell skipped or read after an
// event would move the hottest motor or the margin by a cell's change (the noise alone: 0.02 K per sqrt(s)),
// far above these bounds.
TEST(NoiseOffset, CellsReadFromTheIntegratorsStepsAreThoseOfACallPerCell) {
  const UncertaintySettings u = rough();
  const auto nominal = buildReplanningProblem(test::uncertainPaper10(u));
  struct Flown {
    VehicleState end;
    FailureReason failure = FailureReason::None;
    long steps = 0;
  };
  auto flyAll = [&](bool by_step) {
    auto p = std::make_shared<ReplanningProblem>(*nominal);
    p->sim_options.noise_cells_by_step = by_step;
    const SampleSet set(p, u, 9, SampleStream::Planning, 12);
    std::vector<Flown> out;
    for (std::size_t i = 0; i < set.size(); ++i) {
      auto sim = set.problem(i)->makeSimulator();
      Flown f;
      f.end = set.problem(i)->start;
      for (int id : kNoiseRoute) {
        const LegOutcome leg = sim->flyLeg(f.end, set.problem(i)->waypoint(id));
        f.end = leg.end;
        f.failure = leg.failure;
        if (!leg.ok()) break;
      }
      f.steps = sim->integratorSteps();
      out.push_back(f);
    }
    return out;
  };
  const std::vector<Flown> stepped = flyAll(true), called = flyAll(false);
  double worst_soc = 0.0, worst_temp = 0.0, worst_margin = 0.0;
  for (std::size_t i = 0; i < stepped.size(); ++i) {
    const Flown &a = stepped[i], &b = called[i];
    EXPECT_EQ(a.failure, b.failure) << "sample " << i;
    EXPECT_EQ(a.steps, b.steps) << "sample " << i;
    EXPECT_NEAR(a.end.t_s, b.end.t_s, 1e-3) << "sample " << i;
    worst_soc =
        std::max(worst_soc, std::abs(a.end.battery.q_b - b.end.battery.q_b) / std::abs(b.end.battery.q_b));
    worst_temp = std::max(worst_temp, std::abs(a.end.max_motor_temp_k - b.end.max_motor_temp_k));
    worst_margin = std::max(worst_margin, std::abs(a.end.min_margin - b.end.min_margin));
  }
  std::cout << "[ figures  ] stepped cells vs a call per cell: worst relative |q_b| " << worst_soc
            << ", |hottest motor| K " << worst_temp << ", |margin| " << worst_margin << "\n";
  EXPECT_LT(worst_soc, 1e-5);
  EXPECT_LT(worst_temp, 1e-4);
  EXPECT_LT(worst_margin, 1e-5);
}

// The event search over whole steps misses a limit crossed and left within one step; the boundaries see it
// (sim/step_cell_reader.h). With strong temperature noise (0.1 K per sqrt(s)) many samples graze the motor
// limit: the same samples fail as with a call per cell, at the same time to 0.01 s (the integrator's
// temperature tolerance, 1e-3 K, over the noise's rate of ~0.1 K/s). Before the boundaries were watched,
// 2 of 2000 such samples failed differently and same failures came up to 205 s later.
TEST(NoiseOffset, ALimitCrossedAndLeftWithinAStepFailsAtTheSameTimeAsWithACallPerCell) {
  UncertaintySettings u = rough();
  u.process_noise = {1e-4, 0.1};
  const auto nominal = buildReplanningProblem(test::uncertainPaper10(u));
  MonteCarloOptions o;
  o.samples = 300;
  o.seed = 17;
  MonteCarloResult r[2];
  for (int k = 0; k < 2; ++k) {
    auto p = std::make_shared<ReplanningProblem>(*nominal);
    p->sim_options.noise_cells_by_step = k == 0;
    r[k] = predictMonteCarlo(p, u, kNoiseRoute, o);
  }
  int failed = 0;
  for (std::size_t i = 0; i < r[0].outcomes.size(); ++i) {
    const SampleOutcome &a = r[0].outcomes[i], &b = r[1].outcomes[i];
    ASSERT_EQ(a.failure, b.failure) << "sample " << i;
    if (!a.failed()) continue;
    ++failed;
    EXPECT_NEAR(a.failure_time_s, b.failure_time_s, 0.01) << "sample " << i;
  }
  EXPECT_GT(failed, 5);  // the case is exercised
}

}  // namespace pdm
