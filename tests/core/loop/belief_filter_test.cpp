// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/belief_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mission/mission_flight.h"
#include "support/test_scenarios.h"
#include "uncertainty/sample_problem.h"

namespace pdm {
namespace {

struct FilterFixture {
  Scenario scenario = test::bundledScenario("paper-10wp-uncertain");
  std::shared_ptr<const ReplanningProblem> takeoff;
  FilterFixture() {
    scenario.faults.clear();
    takeoff = takeOffProblem(*buildReplanningProblem(scenario));
  }
  // The take-off telemetry a particle at the nominal state would read, with the voltage shifted.
  [[nodiscard]] TelemetrySample takeoffSample(double voltage_shift_v) const {
    BeliefParticle nominal;
    nominal.battery = takeoff->start.battery;
    nominal.motor1_temp_k = takeoff->start.motor1_temp_k;
    nominal.motor2_temp_k = takeoff->start.motor2_temp_k;
    nominal.model = takeoff->model;
    TelemetrySample z;
    z.commanded_airspeed_mps = takeoff->start.airspeed_mps;
    z.airspeed_mps = z.commanded_airspeed_mps;
    z.commanded_thrust_n = 8.0;
    const PredictedMeasurement m = ParticlePropagator::predict(nominal, z, 0);
    z.voltage_v = m.voltage_v + voltage_shift_v;
    z.current_a = m.current_a;
    z.battery_temp_c = m.battery_temp_c;
    z.motor1_temp_c = m.motor1_temp_c;
    z.motor2_temp_c = m.motor2_temp_c;
    return z;
  }
};

TEST(BeliefFilter, LikelihoodFallsWithTheResidual) {
  const FilterFixture f;
  const SensorSettings sensors;
  const BeliefFilter filter(*f.takeoff, *f.scenario.uncertainty, sensors, 1);
  const TelemetrySample z = f.takeoffSample(0.0);
  PredictedMeasurement m;
  m.voltage_v = z.voltage_v;
  m.current_a = z.current_a;
  m.battery_temp_c = z.battery_temp_c;
  m.motor1_temp_c = z.motor1_temp_c;
  m.motor2_temp_c = z.motor2_temp_c;
  const double at_zero = filter.logLikelihood(m, z);
  m.voltage_v += 0.05;
  const double one_sigma = filter.logLikelihood(m, z);
  EXPECT_DOUBLE_EQ(at_zero, 0.0);
  // One sensor sigma of 0.05 V, widened by the 0.01 V model floor: -0.5 (0.05^2 / (0.05^2 + 0.01^2)).
  EXPECT_NEAR(one_sigma, -0.5 * 0.0025 / (0.0025 + 0.0001), 1e-12);
}

// ProgPy's particle filter once weighted without the measurement; here two measurements that differ only
// in the voltage must give different weights, and the particles whose predicted voltage is nearer the
// measurement must gain weight.
TEST(BeliefFilter, WeightsDependOnTheMeasurement) {
  const FilterFixture f;
  const SensorSettings sensors;  // explicit noise: 0.05 V
  BeliefFilterOptions keep;      // no resampling, so the weights themselves are compared
  keep.resample_below = 0.0;
  BeliefFilter low(*f.takeoff, *f.scenario.uncertainty, sensors, 7, keep);
  BeliefFilter high(*f.takeoff, *f.scenario.uncertainty, sensors, 7, keep);
  const TelemetrySample z_low = f.takeoffSample(-0.1);
  const TelemetrySample z_high = f.takeoffSample(+0.1);
  low.update(z_low);
  high.update(z_high);
  ASSERT_EQ(low.particles().size(), high.particles().size());
  // The same prior (same seed), so any difference comes from the measurement.
  double max_difference = 0.0;
  for (std::size_t i = 0; i < low.weights().size(); ++i)
    max_difference = std::max(max_difference, std::abs(low.weights()[i] - high.weights()[i]));
  EXPECT_GT(max_difference, 1e-3);
  // Weighted mean predicted voltage moves toward each measurement.
  auto meanVoltage = [&](const BeliefFilter& b, const TelemetrySample& z) {
    double v = 0.0;
    for (std::size_t i = 0; i < b.particles().size(); ++i)
      v += b.weights()[i] * ParticlePropagator::predict(b.particles()[i], z, 0).voltage_v;
    return v;
  };
  EXPECT_LT(meanVoltage(low, z_low), meanVoltage(high, z_high));
  // And the SoC estimate with it: a lower voltage means less charge.
  EXPECT_LT(low.summary().soc_mean, high.summary().soc_mean);
}

TEST(BeliefFilter, SameSeedSameParticlesAndDrawIsAResampling) {
  const FilterFixture f;
  const SensorSettings sensors;
  BeliefFilter a(*f.takeoff, *f.scenario.uncertainty, sensors, 3);
  BeliefFilter b(*f.takeoff, *f.scenario.uncertainty, sensors, 3);
  a.update(f.takeoffSample(0.02));
  b.update(f.takeoffSample(0.02));
  EXPECT_EQ(a.weights(), b.weights());
  const auto drawn = a.draw(500, 1);
  ASSERT_EQ(drawn.size(), 500u);
  for (const BeliefParticle& p : drawn) EXPECT_LT(p.origin, a.particles().size());
}

// After a diagnosis the particles' efficiency spreads by the prior's sigma combined with DX's own standard
// error (a product of Gaussians), not by the prior's alone: three samples at 15 A and 22 V with the default
// sensors (0.2 A, 0.05 V, each widened by the filter's floors) pin the efficiency to about 0.004, where the
// preset's prior says 0.03. Without samples behind the estimate, the prior's spread stays.
TEST(BeliefFilter, EfficiencySpreadsByThePriorUpdatedByTheEstimatesStandardError) {
  const FilterFixture f;
  const SensorSettings sensors;
  FaultDiagnosis d;
  d.motor = 2;
  d.magnitude_estimate = 1.0;
  d.efficiency_estimate = 0.4;
  d.efficiency_samples = 3;
  d.mean_current_a = 15.0;
  d.mean_voltage_v = 22.0;
  const double prior = f.scenario.uncertainty->fault.efficiency_sigma;
  ASSERT_GT(prior, 0.0);
  // By hand: the relative error of one sample's drive efficiency, over sqrt(3) samples, times 0.4.
  const double relative = std::hypot(std::hypot(0.2, 0.05) / 15.0, std::hypot(0.05, 0.01) / 22.0);
  const double se = 0.4 * relative / std::sqrt(3.0);
  BeliefFilter measured(*f.takeoff, *f.scenario.uncertainty, sensors, 5);
  EXPECT_NEAR(measured.estimateStandardError(d), se, 1e-12);
  // With the magnitude's three samples too (the failed motor at 0 A, its twin at 15 A), the magnitude's
  // error 2 sigma / 15 / sqrt(3) enters times d e / d m = eta_n - 0.4.
  FaultDiagnosis with_magnitude = d;
  with_magnitude.magnitude_samples = 3;
  with_magnitude.mean_other_motor_current_a = 15.0;
  const double se_m = 2.0 * std::hypot(0.2, 0.05) / 15.0 / std::sqrt(3.0);
  const double eta_n = missionVehicle(f.scenario).eta_m_nominal;
  EXPECT_NEAR(measured.estimateStandardError(with_magnitude), std::hypot(se, (eta_n - 0.4) * se_m), 1e-12);
  measured.diagnose(d, 0.0);
  const double posterior = 1.0 / std::sqrt(1.0 / (prior * prior) + 1.0 / (se * se));
  // The sd of 200 equally weighted normal draws has a relative standard error of 1 / sqrt(2 x 199) = 0.05:
  // 20 % is four of them.
  EXPECT_NEAR(measured.summary().efficiency_sd, posterior, 0.2 * posterior);
  EXPECT_LT(measured.summary().efficiency_sd, 0.25 * prior);

  d.efficiency_samples = 0;
  BeliefFilter unmeasured(*f.takeoff, *f.scenario.uncertainty, sensors, 5);
  EXPECT_EQ(unmeasured.estimateStandardError(d), 0.0);
  unmeasured.diagnose(d, 0.0);
  EXPECT_NEAR(unmeasured.summary().efficiency_sd, prior, 0.2 * prior);
}

}  // namespace
}  // namespace pdm
