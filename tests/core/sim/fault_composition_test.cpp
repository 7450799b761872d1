// SPDX-License-Identifier: GPL-3.0-or-later
// Several faults compose, each from its own onset (docs/simulator.md, "Several faults"): the drive they
// leave, and flights through a second fault.
#include "sim/timed_fault.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "io/scenario_io.h"
#include "io/scenario_reader.h"
#include "mission/mission_flight.h"
#include "mission/seeded_random.h"
#include "sim/simulator.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

TimedFault fault(int motor, double efficiency, double onset_s, double magnitude = 1.0) {
  TimedFault f;
  f.motor = motor;
  f.efficiency = efficiency;
  f.onset_s = onset_s;
  f.magnitude = magnitude;
  return f;
}

VehicleParams edge540Params() {
  return test::bundledScenario("paper-10wp").vehicle;
}

// A vehicle flying straight and level, far from home, with the given faults.
struct LevelFlight {
  Scenario scenario = test::twoWaypointScenario(9000, 0, 0, 30, 20);
  std::shared_ptr<const VehicleModel> model =
      std::make_shared<const VehicleModel>(scenario.vehicle, scenario.home.alt_amsl_m);
  Simulator sim{model, simulatorOptions(scenario)};
  VehicleState start() const {
    return sim.missionStart(*scenario.findWaypoint(1), *scenario.findWaypoint(2));
  }
  LegOutcome fly(std::vector<TimedFault> faults, Trajectory* record = nullptr) {
    sim.setTimedFaults(std::move(faults));
    return sim.flyLeg(start(), *scenario.findWaypoint(2), record);
  }
};

double currentAt(const Trajectory& tr, double t_s) {
  for (const TrajectorySample& s : tr.samples)
    if (s.t_s >= t_s) return s.current_a;
  return tr.samples.back().current_a;
}

double powerAt(const Trajectory& tr, double t_s) {
  for (const TrajectorySample& s : tr.samples)
    if (s.t_s >= t_s) return s.current_a * s.voltage_v;
  return tr.samples.back().current_a * tr.samples.back().voltage_v;
}

}  // namespace

TEST(FaultComposition, OneFaultIsTheSingleFaultDrive) {
  const VehicleParams v = edge540Params();
  for (int motor : {1, 2})
    for (double e : {0.05, 0.4, 0.85})
      for (double m : {0.0, 0.3, 1.0}) {
        const DriveConfig d = driveAt({fault(motor, e, 10.0, m)}, v, 20.0);
        EXPECT_EQ(d, m > 0.0 ? DriveConfig::withMotorFault(v, motor, e, m) : DriveConfig::healthy(v))
            << motor << " " << e << " " << m;
      }
  EXPECT_EQ(driveAt({fault(2, 0.4, 10.0)}, v, 9.0), DriveConfig::healthy(v)) << "before its onset";
}

TEST(FaultComposition, FaultsOfOneMotorLeaveTheLowestEfficiencyAndTheLargestLoss) {
  const VehicleParams v = edge540Params();
  const TimedFault a = fault(2, 0.4, 100.0), b = fault(2, 0.6, 200.0), c = fault(2, 0.3, 300.0, 0.5);
  // b is weaker than a: nothing changes at its onset (it does not replace a).
  EXPECT_EQ(driveAt({a, b}, v, 250.0), DriveConfig::withMotorFault(v, 2, 0.4, 1.0));
  // c at half magnitude gives 0.85 - 0.5 (0.85 - 0.3) = 0.575, above a's 0.4: a's drive stays.
  EXPECT_EQ(driveAt({a, b, c}, v, 350.0), DriveConfig::withMotorFault(v, 2, 0.4, 1.0));
  // The other way round: c first (0.575, half the loss), then a full one at 0.4.
  const DriveConfig cd = driveAt({c}, v, 350.0);
  EXPECT_DOUBLE_EQ(cd.efficiency, 0.575);
  EXPECT_DOUBLE_EQ(cd.power_capacity, 1.5);
  const TimedFault later_a = fault(2, 0.4, 400.0);
  EXPECT_EQ(driveAt({c, later_a}, v, 450.0), DriveConfig::withMotorFault(v, 2, 0.4, 1.0));
  // Order in the list does not matter.
  EXPECT_EQ(driveAt({later_a, c}, v, 450.0), driveAt({c, later_a}, v, 450.0));
}

TEST(FaultComposition, FaultsOfBothMotorsLeaveNoDrive) {
  const VehicleParams v = edge540Params();
  const std::vector<TimedFault> both{fault(2, 0.4, 100.0), fault(1, 0.6, 400.0, 0.2)};
  EXPECT_EQ(driveAt(both, v, 399.0), DriveConfig::withMotorFault(v, 2, 0.4, 1.0));
  const DriveConfig none = driveAt(both, v, 400.0);
  EXPECT_EQ(none.power_capacity, 0.0);
  EXPECT_LE(none.efficiency, 0.4) << "never more efficient than either fault leaves it";
  const Propulsion prop(v);
  EXPECT_EQ(prop.maxThrust(30.0, none), 0.0);
  // A fault of magnitude 0 has not developed: it changes nothing, even beside a fault of the other motor.
  EXPECT_EQ(driveAt({fault(2, 0.4, 100.0), fault(1, 0.6, 400.0, 0.0)}, v, 500.0),
            DriveConfig::withMotorFault(v, 2, 0.4, 1.0));
}

TEST(FaultComposition, AGrowingFaultKeepsGrowingBesideAnother) {
  const VehicleParams v = edge540Params();
  TimedFault growing = fault(2, 0.2, 100.0, 0.5);
  growing.growth_per_s = 0.01;
  const TimedFault fixed = fault(2, 0.5, 150.0);
  // At 160 s the growing fault is at 0.5 + 0.6 = 1.1 -> 1: efficiency 0.2, below fixed's 0.5.
  const DriveConfig d = driveAt({growing, fixed}, v, 160.0);
  EXPECT_DOUBLE_EQ(d.efficiency, 0.2);
  EXPECT_DOUBLE_EQ(d.power_capacity, 1.0);
  EXPECT_EQ(nextGrowthStep({growing, fixed}, 120.5), 121.0);
  EXPECT_EQ(nextGrowthStep({growing, fixed}, 160.0), std::numeric_limits<double>::infinity()) << "grown to 1";
}

TEST(FaultComposition, AddingAFaultNeverRaisesEfficiencyCapacityOrTheSurvivorsShare) {
  const VehicleParams v = edge540Params();
  SeededRandom rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<TimedFault> faults;
    const int n = 1 + static_cast<int>(rng.uniform01() * 3.0);
    for (int k = 0; k < n; ++k)
      faults.push_back(fault(rng.uniform01() < 0.5 ? 1 : 2, rng.uniform(0.05, 0.85), rng.uniform(0.0, 1000.0),
                             rng.uniform01() < 0.5 ? 1.0 : rng.uniform01()));
    std::vector<TimedFault> more = faults;
    more.push_back(fault(rng.uniform01() < 0.5 ? 1 : 2, rng.uniform(0.05, 0.85), rng.uniform(0.0, 1000.0),
                         rng.uniform01() < 0.5 ? 1.0 : rng.uniform01()));
    for (double t = 0.0; t <= 1000.0; t += 50.0) {
      const DriveConfig a = driveAt(faults, v, t), b = driveAt(more, v, t);
      ASSERT_LE(b.efficiency, a.efficiency) << trial << " at " << t;
      ASSERT_LE(b.power_capacity, a.power_capacity) << trial << " at " << t;
      if (b.power_capacity > 0.0) {
        ASSERT_GE(std::max(b.motor1_share, b.motor2_share), std::max(a.motor1_share, a.motor2_share))
            << trial << " at " << t;
      }
    }
  }
}

TEST(FaultComposition, AFaultOfTheOtherMotorStopsLevelFlightWithThrustAtItsOnset) {
  LevelFlight f;
  const LegOutcome one = f.fly({fault(2, 0.4, 30.0)});
  ASSERT_TRUE(one.ok()) << failureReasonName(one.failure);
  const LegOutcome two = f.fly({fault(2, 0.4, 30.0), fault(1, 0.6, 200.0)});
  EXPECT_EQ(two.failure, FailureReason::Thrust);
  EXPECT_NEAR(two.failure_time_s, 200.0, 1e-6);
  // Landing first is a success: the second onset after the arrival changes nothing.
  const LegOutcome late = f.fly({fault(2, 0.4, 30.0), fault(1, 0.6, one.end.t_s + 10.0)});
  EXPECT_TRUE(late.ok());
  EXPECT_EQ(late.end.battery.q_b, one.end.battery.q_b);
}

TEST(FaultComposition, ASecondFaultOfTheSameMotorDrawsMoreCurrentNotLess) {
  // The reported bug: motor 2 stopped at 0.4, then a second fault at 0.3 made the pack current fall and
  // the other motor cool, because the later fault replaced the earlier one.
  LevelFlight f;
  Trajectory one, two, weaker;
  ASSERT_TRUE(f.fly({fault(2, 0.4, 30.0)}, &one).ok());
  ASSERT_TRUE(f.fly({fault(2, 0.4, 30.0), fault(2, 0.3, 150.0)}, &two).ok());
  ASSERT_TRUE(f.fly({fault(2, 0.4, 30.0), fault(2, 0.6, 150.0)}, &weaker).ok());
  EXPECT_EQ(currentAt(two, 100.0), currentAt(one, 100.0)) << "nothing changes before the second onset";
  // The same flight needs the same shaft power: the electrical power V I scales with 1/eta (eq 17).
  EXPECT_NEAR(powerAt(two, 250.0) / powerAt(one, 250.0), 0.4 / 0.3, 1e-6);
  EXPECT_GT(currentAt(two, 250.0) / currentAt(one, 250.0), 0.4 / 0.3) << "and the voltage sags more";
  EXPECT_EQ(currentAt(weaker, 250.0), currentAt(one, 250.0)) << "a weaker second fault changes nothing";
  EXPECT_GT(two.samples.back().motor1_temp_c, one.samples.back().motor1_temp_c);
}

TEST(FaultComposition, AFaultDuringAClimbPlansTheRestOfTheLegAgain) {
  // A steep climb (10.8 deg) planned for two healthy motors: after the fault one motor at 0.2 gives 32 N,
  // not the 45 N that climb needs. The rest of the leg is planned again (shallower, with a helix circle),
  // never flown on with thrust the drive does not have.
  Scenario sc = test::twoWaypointScenario(3000, 0, 570, 30, 20);
  sc.vehicle.motor_thermal_inertia_j_per_k *= 10.0;  // the geometry is under test, not the heat
  auto model = std::make_shared<const VehicleModel>(sc.vehicle, sc.home.alt_amsl_m);
  Simulator sim(model, simulatorOptions(sc));
  const VehicleState s0 = sim.missionStart(*sc.findWaypoint(1), *sc.findWaypoint(2));
  const Waypoint& target = *sc.findWaypoint(2);
  sim.setTimedFaults({fault(2, 0.2, 20.0)});
  Trajectory tr;
  const LegOutcome leg = sim.flyLeg(s0, target, &tr);
  ASSERT_TRUE(leg.ok()) << failureReasonName(leg.failure);
  const Propulsion prop(sc.vehicle);
  const DriveConfig faulted = DriveConfig::withMotorFault(sc.vehicle, 2, 0.2, 1.0);
  double healthy_gamma = 0.0, faulted_gamma = 0.0;
  for (const TrajectorySample& s : tr.samples) {
    if (s.t_s <= 20.0 + 1e-9) {  // the sample at the onset is the state the old drive flew into
      healthy_gamma = std::max(healthy_gamma, s.gamma_deg);
      continue;
    }
    faulted_gamma = std::max(faulted_gamma, s.gamma_deg);
    EXPECT_LE(s.thrust_n, prop.maxThrust(s.airspeed_mps, faulted) * (1.0 + 1e-6)) << "at " << s.t_s;
  }
  EXPECT_LT(faulted_gamma, healthy_gamma) << "the climb after the fault is shallower";
  EXPECT_NEAR(leg.end.z_m, 570, sc.simulation.tolerance_z_m);
}

TEST(FaultComposition, TheLoaderRefusesAnEfficiencyAboveTheVehiclesNominal) {
  const std::string base = R"({"fileType": "pdm-scenario", "version": 1, "vehicle": "edge540",
    "waypoints": [{"id": 1, "x_m": 0, "y_m": 0, "z_m": 0, "reward": 1},
                  {"id": 2, "x_m": 3000, "y_m": 0, "z_m": 100, "reward": 5}],
    "initial_route": [1, 2, 1],
    "faults": [{"type": "motor_failure", "motor": 2, "efficiency": EFF, "onset": {"time_s": 10}}]})";
  auto load = [&](const std::string& eff) {
    std::string text = base;
    text.replace(text.find("EFF"), 3, eff);
    return parseScenarioJson(nlohmann::json::parse(text), ".");
  };
  EXPECT_TRUE(load("0.85").ok()) << "the nominal itself is allowed (a fault of no consequence)";
  const ScenarioLoadResult r = load("0.9");
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.issues.size(), 1u);
  EXPECT_EQ(r.issues.front().path, "/faults/0/efficiency");
  EXPECT_NE(r.issues.front().message.find("0.85"), std::string::npos) << r.issues.front().message;
}

}  // namespace pdm
