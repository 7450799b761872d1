// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/belief_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

}  // namespace
}  // namespace pdm
