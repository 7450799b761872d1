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

struct ReferenceComparison {
  StateArray cvode{};
  StateArray reference{};
  double cvode_voltage = 0.0;
  double reference_voltage = 0.0;
  double discharged_c = 0.0;
};

// Speed change, climbing turn and the start of a straight, with the faulted drive (stiffest case), flown
// by the simulator with `options` and by RK4 at 0.01 s over the same segments.
ReferenceComparison compareWithReference(const SimulatorOptions& options) {
  Scenario sc = test::twoWaypointScenario(-2500, 3000, 600, 40, 25);
  auto model = std::make_shared<const VehicleModel>(sc.vehicle, sc.home.alt_amsl_m);
  Simulator sim(model, options);
  VehicleState start = sim.missionStart(*sc.findWaypoint(1), *sc.findWaypoint(2));
  start.heading_rad = 0.0;
  start.airspeed_mps = 30.0;
  start.drive = DriveConfig::withMotorFault(sc.vehicle, 2, 0.4, 1.0);
  const Waypoint& target = *sc.findWaypoint(2);
  const LegPlan plan = sim.planLeg(start, target);
  EXPECT_TRUE(plan.ok());
  EXPECT_GE(plan.segments.size(), 3u);

  FlightDynamics reference(*model);
  StateArray y = start.toArray();
  double t = start.t_s;
  for (std::size_t i = 0; i + 1 < plan.segments.size(); ++i) {
    reference.setSegment(plan.segments[i], start.drive, t);
    reference.setTarget(false, 0.0);
    y = rk4(reference, y, t, plan.segments[i].duration_s, 0.01);
    t += plan.segments[i].duration_s;
  }
  const LegOutcome cv = sim.flyLegFor(start, target, t - start.t_s);
  EXPECT_TRUE(cv.ok()) << failureReasonName(cv.failure);
  ReferenceComparison r;
  r.cvode = cv.end.toArray();
  r.reference = y;
  r.cvode_voltage = model->battery().terminalVoltage(cv.end.battery);
  r.reference_voltage = model->battery().terminalVoltage({y[kQb], y[kQcp], y[kQcs], y[kBatteryTemp]});
  r.discharged_c = start.battery.q_b - y[kQb];
  return r;
}

}  // namespace

TEST(FlightIntegration, CvodeConvergesToFineFixedStepReference) {
  SimulatorOptions tight;
  tight.rtol = 1e-9;
  tight.voltage_tolerance_v = 1e-7;
  tight.temperature_tolerance_k = 1e-7;
  const ReferenceComparison r = compareWithReference(tight);
  EXPECT_GT(r.discharged_c, 1000.0);   // a real discharge was compared
  EXPECT_NEAR(r.cvode[kQb], r.reference[kQb], 1e-3);
  EXPECT_NEAR(r.cvode[kQcp], r.reference[kQcp], 1e-4);
  EXPECT_NEAR(r.cvode[kQcs], r.reference[kQcs], 1e-3);
  EXPECT_NEAR(r.cvode[kMotor1Temp], r.reference[kMotor1Temp], 1e-5);
  EXPECT_NEAR(r.cvode[kBatteryTemp], r.reference[kBatteryTemp], 1e-5);
  EXPECT_NEAR(r.cvode_voltage, r.reference_voltage, 1e-6);
}

TEST(FlightIntegration, DefaultTolerancesKeepVoltageAndTemperatureAccurate) {
  // The planners' setting: what matters is the voltage (end of discharge) and the temperatures (limits).
  const ReferenceComparison r = compareWithReference(SimulatorOptions{});
  EXPECT_NEAR(r.cvode_voltage, r.reference_voltage, 5e-3);                        // of ~38 V
  EXPECT_NEAR(r.cvode[kMotor1Temp], r.reference[kMotor1Temp], 0.01);              // kelvin
  EXPECT_NEAR(r.cvode[kBatteryTemp], r.reference[kBatteryTemp], 0.01);
  EXPECT_NEAR(r.cvode[kQb], r.reference[kQb], 1e-3 * r.discharged_c);             // 0.1 % of the charge used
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
  // The closed form is at a constant h: the paper's h, not the forced-convection h(v) away from v_c.
  sc.vehicle.motor_cooling_speed_exponent = 0.0;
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
