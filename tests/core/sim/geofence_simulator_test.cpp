// SPDX-License-Identifier: GPL-3.0-or-later
// Legs that keep a geofence (docs/simulator.md, "Geofences"): a leg whose track would cross an exclusion zone
// is flown around it through detour points, its whole flown track (turns and helix circles included) keeps
// the margin, checked on a dense recording; no detour exists for a target inside a zone (failure geofence at
// once); the fence holds only from fence_from_s; inclusion fences keep the track inside; detours hold in
// wind.
#include <gtest/gtest.h>

#include <cmath>

#include "mission/mission_flight.h"
#include "sim/simulator.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

struct FenceRig {
  Scenario scenario;
  std::shared_ptr<const VehicleModel> model;
  std::unique_ptr<Simulator> sim;
  FenceRig(Scenario s, const Geofence& fence, double dt_s = 1.0) : scenario(std::move(s)) {
    scenario.geofence = fence;
    scenario.simulation.dt_s = dt_s;
    model = std::make_shared<const VehicleModel>(scenario.vehicle, scenario.home.alt_amsl_m);
    sim = std::make_unique<Simulator>(model, simulatorOptions(scenario));
  }
  VehicleState start() const {
    return sim->missionStart(*scenario.findWaypoint(1), *scenario.findWaypoint(2));
  }
  const Waypoint& target() const { return *scenario.findWaypoint(2); }
};

Geofence noFlyCircle(double x, double y, double r, double margin) {
  Geofence f;
  f.margin_m = margin;
  f.circles.push_back({false, x, y, r});
  return f;
}

// The least clearance of the recorded track from the zones (exclusion circles: distance - radius).
double leastClearance(const Trajectory& tr, const Geofence& f) {
  double least = 1e300;
  for (const TrajectorySample& s : tr.samples)
    for (const FenceCircle& c : f.circles)
      least = std::min(least, c.inclusion ? c.radius_m - std::hypot(s.x_m - c.x_m, s.y_m - c.y_m)
                                          : std::hypot(s.x_m - c.x_m, s.y_m - c.y_m) - c.radius_m);
  return least;
}

TEST(GeofenceSimulator, ALegThroughANoFlyZoneIsFlownAroundItByTheMargin) {
  const Geofence f = noFlyCircle(3000, 0, 600, 100);
  FenceRig rig(test::twoWaypointScenario(6000, 0, 0, 35, 20), f);
  Trajectory tr;
  const LegOutcome leg = rig.sim->flyLeg(rig.start(), rig.target(), &tr);
  ASSERT_TRUE(leg.ok()) << failureReasonName(leg.failure);
  EXPECT_FALSE(leg.detour.empty());
  EXPECT_GE(leastClearance(tr, f), 100.0 - 1.0) << "samples every second, chords of 35 m";
  // Longer than the direct flight, which goes straight through.
  FenceRig direct(test::twoWaypointScenario(6000, 0, 0, 35, 20), Geofence{});
  const LegOutcome straight = direct.sim->flyLeg(direct.start(), direct.target());
  ASSERT_TRUE(straight.ok());
  EXPECT_GT(leg.end.t_s, straight.end.t_s + 1.0);
  EXPECT_LT(leg.end.battery.q_b, straight.end.battery.q_b);
  EXPECT_TRUE(leg.end.hasVisited(2));
  EXPECT_FALSE(leg.end.hasVisited(0)) << "detour points are not waypoints";
}

TEST(GeofenceSimulator, AZoneAwayFromTheTrackChangesNothingBitForBit) {
  FenceRig fenced(test::twoWaypointScenario(6000, 0, 0, 35, 20), noFlyCircle(3000, 3000, 500, 50), 5.0);
  FenceRig free(test::twoWaypointScenario(6000, 0, 0, 35, 20), Geofence{}, 5.0);
  const LegOutcome a = fenced.sim->flyLeg(fenced.start(), fenced.target());
  const LegOutcome b = free.sim->flyLeg(free.start(), free.target());
  ASSERT_TRUE(a.ok());
  EXPECT_TRUE(a.detour.empty());
  EXPECT_EQ(a.end.t_s, b.end.t_s);
  EXPECT_EQ(a.end.battery.q_b, b.end.battery.q_b);
}

TEST(GeofenceSimulator, ATargetInsideAnExclusionZoneFailsWithGeofence) {
  FenceRig rig(test::twoWaypointScenario(6000, 0, 0, 35, 20), noFlyCircle(6000, 0, 300, 0));
  const LegOutcome leg = rig.sim->flyLeg(rig.start(), rig.target());
  EXPECT_EQ(leg.failure, FailureReason::Geofence);
  EXPECT_EQ(failureReasonName(leg.failure), "geofence");
}

TEST(GeofenceSimulator, TheFenceHoldsOnlyFromFenceFrom) {
  Scenario s = test::twoWaypointScenario(6000, 0, 0, 35, 20);
  s.geofence = noFlyCircle(3000, 0, 600, 100);
  SimulatorOptions o = simulatorOptions(s);
  o.fence_from_s = 1e9;
  auto model = std::make_shared<const VehicleModel>(s.vehicle, s.home.alt_amsl_m);
  Simulator sim(model, o);
  const LegOutcome leg =
      sim.flyLeg(sim.missionStart(*s.findWaypoint(1), *s.findWaypoint(2)), *s.findWaypoint(2));
  ASSERT_TRUE(leg.ok());
  EXPECT_TRUE(leg.detour.empty()) << "before fence_from_s the leg flies straight through";
  EXPECT_FALSE(sim.fenceActive(0.0));
  sim.setFenceFrom(0.0);
  EXPECT_TRUE(sim.fenceActive(0.0));
}

TEST(GeofenceSimulator, AHandMadeStateWhoseTurnCannotKeepTheZoneFailsAtTheBreach) {
  // Heading straight at a zone 150 m ahead at 35 m/s: the turn of ~340 m radius cannot avoid it.
  const Geofence f = noFlyCircle(400, 0, 200, 0);
  FenceRig rig(test::twoWaypointScenario(0, 6000, 0, 35, 20), f);
  VehicleState s = rig.start();
  s.heading_rad = 0.0;
  Trajectory tr;
  const LegOutcome leg = rig.sim->flyLeg(s, rig.target(), &tr);
  ASSERT_EQ(leg.failure, FailureReason::Geofence);
  // The flight stops where it would enter the zone (an immediate failure at the start when it is planned
  // around, since no detour keeps it).
  EXPECT_LE(std::hypot(leg.end.x_m - 400, leg.end.y_m) - 200, 5.0 + 400.0);
}

TEST(GeofenceSimulator, InclusionFenceKeepsTheTrackInside) {
  // A long turn back to a target behind: an inclusion circle too tight for the turn toward the outside
  // forces a detour the other way, or the leg fails; either way the track never leaves the circle.
  Geofence f;
  f.margin_m = 50;
  f.circles.push_back({true, 0, 0, 2500});
  FenceRig rig(test::twoWaypointScenario(-1500, 0, 0, 30, 25), f);
  VehicleState s = rig.start();
  s.heading_rad = 0.0;  // flying east, the target is to the west
  Trajectory tr;
  const LegOutcome leg = rig.sim->flyLeg(s, rig.target(), &tr);
  EXPECT_TRUE(leg.ok() || leg.failure == FailureReason::Geofence) << failureReasonName(leg.failure);
  if (leg.ok()) {
    EXPECT_GE(leastClearance(tr, f), 50.0 - 1.0);
  }
  // A target outside the fence cannot be reached.
  FenceRig out(test::twoWaypointScenario(4000, 0, 0, 30, 25), f);
  EXPECT_EQ(out.sim->flyLeg(out.start(), out.target()).failure, FailureReason::Geofence);
}

TEST(GeofenceSimulator, HelixCirclesOfADescentKeepTheFenceToo) {
  // A steep descent near the target needs helix circles, flown at the start of the leg: a zone beside
  // the start that the circles would sweep is kept clear of (detoured) or the leg fails, never breached.
  Scenario sc = test::twoWaypointScenario(1500, 0, 0, 30, 20);
  Geofence f = noFlyCircle(0, 700, 200, 30);
  FenceRig rig(sc, f);
  VehicleState s = rig.start();
  s.z_m = 900.0;  // 900 m above the target, 1.5 km away: more than the glide reaches straight
  Trajectory tr;
  const LegOutcome leg = rig.sim->flyLeg(s, rig.target(), &tr);
  bool helix = false;
  for (const TrajectorySample& t : tr.samples) helix = helix || std::abs(t.bank_deg) > 1.0;
  EXPECT_TRUE(helix);
  EXPECT_TRUE(leg.ok() || leg.failure == FailureReason::Geofence) << failureReasonName(leg.failure);
  EXPECT_GE(leastClearance(tr, f), leg.ok() ? 30.0 - 1.0 : -1.0);
}

TEST(GeofenceSimulator, DetoursHoldInASteadyWind) {
  Scenario sc = test::twoWaypointScenario(6000, 0, 0, 35, 20);
  Environment env;
  env.wind = WindForecast{8.0, 0.0};  // from the north
  sc.environment = env;
  const Geofence f = noFlyCircle(3000, 0, 600, 100);
  FenceRig rig(sc, f);
  Trajectory tr;
  const LegOutcome leg = rig.sim->flyLeg(rig.start(), rig.target(), &tr);
  ASSERT_TRUE(leg.ok()) << failureReasonName(leg.failure);
  EXPECT_FALSE(leg.detour.empty());
  EXPECT_GE(leastClearance(tr, f), 100.0 - 1.0);
}

}  // namespace
}  // namespace pdm
