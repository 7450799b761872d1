// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/propulsion.h"

#include <gtest/gtest.h>

#include "support/test_scenarios.h"

namespace pdm {

TEST(Propulsion, PropellerEfficiencyPeaksAtCruiseSpeed) {
  const Scenario s = test::bundledScenario("paper-10wp");
  const Propulsion prop(s.vehicle);
  const double vc = s.vehicle.cruise_speed_mps;
  EXPECT_DOUBLE_EQ(prop.propellerEfficiency(vc), s.vehicle.eta_p_max);   // eq 18
  EXPECT_LT(prop.propellerEfficiency(0.8 * vc), s.vehicle.eta_p_max);
  EXPECT_LT(prop.propellerEfficiency(1.2 * vc), s.vehicle.eta_p_max);
  EXPECT_NEAR(prop.propellerEfficiency(0.5 * vc), 0.75 * s.vehicle.eta_p_max, 1e-12);
}

TEST(Propulsion, ChargeRateFollowsEquation17) {
  const Scenario s = test::bundledScenario("paper-10wp");
  const Propulsion prop(s.vehicle);
  const DriveConfig healthy = DriveConfig::healthy(s.vehicle);
  const PowerDemand d = prop.demand(20.0, 30.0, healthy);
  const double voltage = 38.0;
  const double expected_current =
      20.0 * 30.0 / (s.vehicle.eta_t * s.vehicle.eta_m_nominal * prop.propellerEfficiency(30.0) * voltage);
  EXPECT_NEAR(d.electrical_power_w / voltage, expected_current, 1e-12);
}

TEST(Propulsion, MotorFaultRaisesPowerByEfficiencyRatio) {
  const Scenario s = test::bundledScenario("paper-10wp");
  const Propulsion prop(s.vehicle);
  const DriveConfig healthy = DriveConfig::healthy(s.vehicle);
  const DriveConfig faulted = DriveConfig::withMotorFault(s.vehicle, 2, 0.4, 1.0);
  const PowerDemand h = prop.demand(25.0, 35.0, healthy);
  const PowerDemand f = prop.demand(25.0, 35.0, faulted);
  EXPECT_NEAR(f.electrical_power_w / h.electrical_power_w, 0.85 / 0.4, 1e-12);
  // Motor 1 carries everything: its current goes from I/2 to 2.125 I, its R I^2 heating ~18x.
  EXPECT_DOUBLE_EQ(faulted.motor1_share, 1.0);
  EXPECT_DOUBLE_EQ(faulted.motor2_share, 0.0);
  const double current_ratio = (faulted.motor1_share * f.electrical_power_w) / (healthy.motor1_share * h.electrical_power_w);
  EXPECT_NEAR(current_ratio * current_ratio, (2.0 * 2.125) * (2.0 * 2.125), 1e-9);
  // One working motor: the available thrust falls to a single motor's, at the fault's efficiency.
  EXPECT_NEAR(prop.maxThrust(35.0, faulted) / prop.maxThrust(35.0, healthy), 0.4 / (2.0 * 0.85), 1e-12);
}

TEST(Propulsion, FaultMagnitudeInterpolatesEfficiency) {
  const Scenario s = test::bundledScenario("paper-10wp");
  const DriveConfig half = DriveConfig::withMotorFault(s.vehicle, 1, 0.4, 0.5);
  EXPECT_NEAR(half.efficiency, 0.85 - 0.5 * (0.85 - 0.4), 1e-12);
  EXPECT_NEAR(half.motor1_share + half.motor2_share, 1.0, 1e-12);
  EXPECT_LT(half.motor1_share, half.motor2_share);   // motor 1 is the failing one
  EXPECT_EQ(DriveConfig::withMotorFault(s.vehicle, 2, 0.4, 0.0), DriveConfig::healthy(s.vehicle));
}

}  // namespace pdm
