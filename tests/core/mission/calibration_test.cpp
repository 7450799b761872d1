// SPDX-License-Identifier: GPL-3.0-or-later
// The calibration targets of docs/calibration.md for the bundled Edge 540 (paper Section 8): what the
// vehicle file's values must keep true when they are tuned further.
#include <gtest/gtest.h>

#include "mission/mission_flight.h"
#include "support/test_scenarios.h"

namespace pdm {

TEST(Calibration, HealthyVehicleCompletesPaper10InitialRouteWithMargin) {
  Scenario sc = test::bundledScenario("paper-10wp");
  sc.faults.clear();
  auto model = std::make_shared<const VehicleModel>(sc.vehicle, sc.home.alt_amsl_m);
  Simulator sim(model, simulatorOptions(sc));
  const InitialFlight f = flyInitialRoute(sim, sc, false);
  ASSERT_TRUE(f.outcome.ok()) << failureReasonName(f.outcome.failure) << " at " << f.outcome.failure_time_s;
  const double soc = model->battery().soc(f.outcome.end.battery.q_b);
  EXPECT_GE(soc, 0.1);
  EXPECT_LE(soc, 0.3);
  EXPECT_EQ(f.outcome.end.visited.size(), 10u);
  EXPECT_LT(f.outcome.end.max_motor_temp_k, sc.vehicle.motor_temp_limit_c + kCelsiusToKelvin);
}

TEST(Calibration, FaultedVehicleCannotCompletePaper10InitialRoute) {
  const Scenario sc = test::bundledScenario("paper-10wp");
  auto model = std::make_shared<const VehicleModel>(sc.vehicle, sc.home.alt_amsl_m);
  Simulator sim(model, simulatorOptions(sc));
  const InitialFlight f = flyInitialRoute(sim, sc, false);
  EXPECT_FALSE(f.outcome.ok());
  EXPECT_NE(f.outcome.failure, FailureReason::NotHome);
}

TEST(Calibration, StraightCruiseAtCruiseSpeedLastsAtLeastTwentyMinutes) {
  Scenario sc = test::twoWaypointScenario(500000, 0, 0, 35, 20);
  sc.waypoints[1].airspeed_mps = sc.vehicle.cruise_speed_mps;
  auto model = std::make_shared<const VehicleModel>(sc.vehicle, sc.home.alt_amsl_m);
  Simulator sim(model, simulatorOptions(sc));
  const LegOutcome leg = sim.flyLeg(sim.missionStart(*sc.findWaypoint(1), *sc.findWaypoint(2)), *sc.findWaypoint(2));
  EXPECT_EQ(leg.failure, FailureReason::EndOfDischarge);
  EXPECT_GE(leg.failure_time_s, 25.0 * 60.0);
  EXPECT_LE(leg.failure_time_s, 40.0 * 60.0);
}

}  // namespace pdm
