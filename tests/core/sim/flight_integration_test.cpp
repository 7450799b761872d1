// SPDX-License-Identifier: GPL-3.0-or-later
// The simulator's CVODE integration against references: a fine fixed-step RK4 of the same dynamics, and the
// closed-form time at which a faulted motor reaches its limit at constant current.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "mission/mission_flight.h"
#include "model/motor_thermal.h"
#include "sim/flight_dynamics.h"
#include "sim/simulator.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

using StateArray = std::array<double, kStateSize>;

StateArray rk4(FlightDynamics& f, StateArray y, double t0, double duration, double h) {
  double t = t0;
  const double t_end = t0 + duration;
  while (t < t_end - 1e-12) {
    const double dt = std::min(h, t_end - t);
    StateArray k1, k2, k3, k4, tmp;
    f.derivatives(t, y.data(), k1.data());
    for (int i = 0; i < kStateSize; ++i) tmp[i] = y[i] + 0.5 * dt * k1[i];
    f.derivatives(t + 0.5 * dt, tmp.data(), k2.data());
    for (int i = 0; i < kStateSize; ++i) tmp[i] = y[i] + 0.5 * dt * k2[i];
    f.derivatives(t + 0.5 * dt, tmp.data(), k3.data());
    for (int i = 0; i < kStateSize; ++i) tmp[i] = y[i] + dt * k3[i];
    f.derivatives(t + dt, tmp.data(), k4.data());
    for (int i = 0; i < kStateSize; ++i) y[i] += dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    t += dt;
  }
  return y;
}

}  // namespace

TEST(FlightIntegration, CvodeMatchesFineFixedStepReference) {
  // Speed change, climbing turn and the start of a straight, with the faulted drive (stiffest case).
  Scenario sc = test::twoWaypointScenario(-2500, 3000, 600, 40, 25);
  auto model = std::make_shared<const VehicleModel>(sc.vehicle, sc.home.alt_amsl_m);
  Simulator sim(model, simulatorOptions(sc));
  VehicleState start = sim.missionStart(*sc.findWaypoint(1), *sc.findWaypoint(2));
  start.heading_rad = 0.0;
  start.airspeed_mps = 30.0;
  start.drive = DriveConfig::withMotorFault(sc.vehicle, 2, 0.4, 1.0);
  const Waypoint& target = *sc.findWaypoint(2);
  const LegPlan plan = sim.planLeg(start, target);
  ASSERT_TRUE(plan.ok());
  ASSERT_GE(plan.segments.size(), 3u);

  FlightDynamics reference(*model);
  StateArray y = start.toArray();
  double t = start.t_s;
  double compared_until = 0.0;
  for (std::size_t i = 0; i + 1 < plan.segments.size(); ++i) {
    reference.setSegment(plan.segments[i], start.drive, t);
    reference.setTarget(false, 0, 0, 1, 0);
    y = rk4(reference, y, t, plan.segments[i].duration_s, 0.01);
    t += plan.segments[i].duration_s;
    compared_until += plan.segments[i].duration_s;
  }
  const LegOutcome cv = sim.flyLegFor(start, target, compared_until);
  ASSERT_TRUE(cv.ok()) << failureReasonName(cv.failure);
  const StateArray c = cv.end.toArray();
  EXPECT_NEAR(c[kX], y[kX], 0.05);
  EXPECT_NEAR(c[kY], y[kY], 0.05);
  EXPECT_NEAR(c[kZ], y[kZ], 0.05);
  EXPECT_NEAR(c[kSpeed], y[kSpeed], 1e-6);
  EXPECT_NEAR(c[kQb], y[kQb], 0.05);                   // coulombs out of 43200
  EXPECT_NEAR(c[kMotor1Temp], y[kMotor1Temp], 2e-3);   // kelvin
  EXPECT_NEAR(c[kBatteryTemp], y[kBatteryTemp], 2e-3);
  EXPECT_NEAR(c[kChargeDrawn], y[kChargeDrawn], 0.05);
  EXPECT_NEAR(model->battery().terminalVoltage(cv.end.battery),
              model->battery().terminalVoltage({y[kQb], y[kQcp], y[kQcs], y[kBatteryTemp]}), 1e-3);
}

TEST(FlightIntegration, MotorLimitCrossingMatchesClosedForm) {
  // A near-ideal battery (constant voltage) makes the current constant, so eq 21 has a closed form.
  Scenario sc = test::twoWaypointScenario(200000, 0, 0, 35, 20);
  BatteryParams& cell = sc.vehicle.cell;
  cell.qMax = cell.CMax = 1e9;
  cell.Cbp0 = cell.Cbp1 = cell.Cbp2 = 0.0;
  cell.Cbp3 = 1e9 / 3.8;
  cell.Rs = cell.Rcp0 = 1e-7;
  cell.Rcp1 = 0.0;
  cell.Rp = 1e15;
  sc.vehicle.pack_charge_c = 1e9;
  auto model = std::make_shared<const VehicleModel>(sc.vehicle, sc.home.alt_amsl_m);
  Simulator sim(model, simulatorOptions(sc));
  VehicleState start = sim.missionStart(*sc.findWaypoint(1), *sc.findWaypoint(2));
  start.drive = DriveConfig::withMotorFault(sc.vehicle, 2, 0.4, 1.0);
  Trajectory tr;
  const LegOutcome leg = sim.flyLeg(start, *sc.findWaypoint(2), &tr);
  ASSERT_EQ(leg.failure, FailureReason::MotorTemperature);
  ASSERT_GE(tr.samples.size(), 3u);
  const double current = tr.samples[1].current_a;
  EXPECT_NEAR(tr.samples.back().current_a, current, 1e-3 * current);   // constant indeed
  const double expected = model->motorThermal().timeToReach(start.motor1_temp_k, current,
                                                            sc.vehicle.motor_temp_limit_c + kCelsiusToKelvin);
  EXPECT_NEAR(leg.failure_time_s - start.t_s, expected, 1.0);
  EXPECT_NEAR(leg.end.motor1_temp_k, sc.vehicle.motor_temp_limit_c + kCelsiusToKelvin, 1e-3);
}

}  // namespace pdm
