// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mission/mission_flight.h"
#include "model/atmosphere.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

struct SimulatorRig {
  Scenario scenario;
  std::shared_ptr<const VehicleModel> model;
  std::unique_ptr<Simulator> sim;
  explicit SimulatorRig(Scenario s) : scenario(std::move(s)) {
    model = std::make_shared<const VehicleModel>(scenario.vehicle, scenario.home.alt_amsl_m);
    sim = std::make_unique<Simulator>(model, simulatorOptions(scenario));
  }
  VehicleState start() const { return sim->missionStart(*scenario.findWaypoint(1), *scenario.findWaypoint(2)); }
};

// Circle through three points: its radius.
double circumradius(double ax, double ay, double bx, double by, double cx, double cy) {
  const double a = std::hypot(bx - cx, by - cy), b = std::hypot(ax - cx, ay - cy), c = std::hypot(ax - bx, ay - by);
  const double area2 = std::abs((bx - ax) * (cy - ay) - (cx - ax) * (by - ay));
  return a * b * c / (2.0 * area2);
}

}  // namespace

TEST(Simulator, SteadyLevelCruiseHasThrustEqualToDrag) {
  SimulatorRig rig(test::twoWaypointScenario(6000, 0, 0, 35, 20));
  Trajectory tr;
  const LegOutcome leg = rig.sim->flyLeg(rig.start(), *rig.scenario.findWaypoint(2), &tr);
  ASSERT_TRUE(leg.ok()) << failureReasonName(leg.failure);
  ASSERT_GT(tr.samples.size(), 10u);
  for (const TrajectorySample& s : tr.samples) {
    EXPECT_NEAR(s.thrust_n, s.drag_n, 1e-9 * s.drag_n);
    EXPECT_NEAR(s.lift_n, rig.scenario.vehicle.mass_kg * kGravity_mps2, 1e-9);
  }
}

TEST(Simulator, TurnRadiusMatchesEquation10) {
  SimulatorRig rig(test::twoWaypointScenario(-4000, 0, 0, 30, 25));
  VehicleState s = rig.start();
  s.heading_rad = 0.0;   // flying east, the target is behind: a long turn first
  Trajectory tr;
  const LegOutcome leg = rig.sim->flyLeg(s, *rig.scenario.findWaypoint(2), &tr);
  ASSERT_TRUE(leg.ok());
  std::vector<TrajectorySample> turn;
  for (const TrajectorySample& t : tr.samples)
    if (std::abs(t.bank_deg) > 1.0) turn.push_back(t);
  ASSERT_GE(turn.size(), 5u);
  const double r = circumradius(turn[0].x_m, turn[0].y_m, turn[turn.size() / 2].x_m, turn[turn.size() / 2].y_m,
                                turn[turn.size() - 2].x_m, turn[turn.size() - 2].y_m);
  const double phi = 25.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(r, 30.0 * 30.0 / (kGravity_mps2 * std::tan(phi)), 0.5);
  EXPECT_NEAR(leg.end.x_m, -4000.0, 1.0);
  EXPECT_NEAR(leg.end.y_m, 0.0, 1.0);
}

TEST(Simulator, WaypointIsReachedWithinTolerance) {
  Scenario sc = test::twoWaypointScenario(3000, 2500, 300, 30, 20);
  sc.simulation.tolerance_x_m = sc.simulation.tolerance_y_m = 2.0;
  sc.simulation.tolerance_z_m = 1.0;
  SimulatorRig rig(sc);
  const VehicleState start = rig.start();
  const LegOutcome leg = rig.sim->flyLeg(start, *sc.findWaypoint(2));
  ASSERT_TRUE(leg.ok()) << failureReasonName(leg.failure);
  EXPECT_NEAR(leg.end.x_m, 3000.0, 2.0);
  EXPECT_NEAR(leg.end.y_m, 2500.0, 2.0);
  EXPECT_NEAR(leg.end.z_m, 300.0, 1.0);
  ASSERT_EQ(leg.end.visited.size(), 2u);
  EXPECT_EQ(leg.end.visited.back(), 2);
  EXPECT_DOUBLE_EQ(leg.end.reward, start.reward + 10.0);
  // Flying there again adds no reward: rewards count distinct waypoints.
  VehicleState back = leg.end;
  const LegOutcome home = rig.sim->flyLeg(back, *sc.findWaypoint(1));
  ASSERT_TRUE(home.ok());
  const LegOutcome again = rig.sim->flyLeg(home.end, *sc.findWaypoint(2));
  ASSERT_TRUE(again.ok());
  EXPECT_DOUBLE_EQ(again.end.reward, leg.end.reward);
}

TEST(Simulator, ClimbBeyondGammaMaxFliesAHelix) {
  SimulatorRig rig(test::twoWaypointScenario(1500, 0, 1200, 30, 20));
  const VehicleState start = rig.start();
  const LegPlan plan = rig.sim->planLeg(start, *rig.scenario.findWaypoint(2));
  ASSERT_TRUE(plan.ok());
  bool helix = false;
  for (const FlightSegment& s : plan.segments) {
    helix = helix || s.kind == SegmentKind::Helix;
    EXPECT_LE(s.gamma_rad, rig.scenario.vehicle.gamma_max_deg * std::numbers::pi / 180.0 + 1e-9);
  }
  EXPECT_TRUE(helix);
  const LegOutcome leg = rig.sim->flyLeg(start, *rig.scenario.findWaypoint(2));
  ASSERT_TRUE(leg.ok()) << failureReasonName(leg.failure);
  EXPECT_NEAR(leg.end.z_m, 1200.0, 1.0);
}

TEST(Simulator, DescentsNeverNeedNegativeThrust) {
  Scenario sc = test::twoWaypointScenario(2000, 1000, 0, 35, 20);
  sc.waypoints[0].z_m = 900;   // start high above the target
  SimulatorRig rig(sc);
  Trajectory tr;
  const LegOutcome leg = rig.sim->flyLeg(rig.start(), *sc.findWaypoint(2), &tr);
  ASSERT_TRUE(leg.ok()) << failureReasonName(leg.failure);
  for (const TrajectorySample& s : tr.samples) {
    EXPECT_GE(s.thrust_n, 0.0);
    EXPECT_GE(s.gamma_deg, -rig.scenario.vehicle.gamma_max_deg - 1e-9);
  }
  EXPECT_NEAR(leg.end.z_m, 0.0, 1.0);
}

TEST(Simulator, TooSlowForTheBankIsAStall) {
  Scenario sc = test::twoWaypointScenario(-3000, 0, 0, 30, 25);
  sc.vehicle.cl_max = 0.2;   // stall speed now above 30 m/s
  SimulatorRig rig(sc);
  const LegOutcome leg = rig.sim->flyLeg(rig.start(), *sc.findWaypoint(2));
  EXPECT_EQ(leg.failure, FailureReason::Stall);
}

}  // namespace pdm
