// SPDX-License-Identifier: GPL-3.0-or-later
// Wind physics of the simulator (docs/uncertainty.md section 1): the aircraft flies its airspeed through the
// air mass and crabs to hold each leg's ground track, so a headwind leg takes distance / (V - w), the crab
// angle is asin(crosswind / V), a closed circuit costs more energy in a steady wind than in calm air, the
// turns drift, and a wind the aircraft cannot make headway against fails the leg with reason `wind`.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mission/mission_flight.h"
#include "model/atmosphere.h"
#include "sim/simulator.h"
#include "support/test_scenarios.h"
#include "support/test_units.h"

namespace pdm {
namespace {

using test::kDeg;

struct WindRig {
  Scenario scenario;
  std::shared_ptr<const VehicleModel> model;
  std::unique_ptr<Simulator> sim;
  WindRig(Scenario s, WindVector wind) : scenario(std::move(s)) {
    model = std::make_shared<const VehicleModel>(scenario.vehicle, scenario.home.alt_amsl_m);
    SimulatorOptions o = simulatorOptions(scenario);
    o.wind = wind;
    sim = std::make_unique<Simulator>(model, o);
  }
  VehicleState start(double heading_rad) const {
    VehicleState s = sim->missionStart(*scenario.findWaypoint(1), *scenario.findWaypoint(2));
    s.heading_rad = heading_rad;
    return s;
  }
};

}  // namespace

TEST(Wind, FromForecastPointsWhereTheWindBlowsTo) {
  const WindVector west = WindVector::fromForecast(5, 270);  // from the west: toward the east
  EXPECT_NEAR(west.east_mps, 5.0, 1e-12);
  EXPECT_NEAR(west.north_mps, 0.0, 1e-12);
  const WindVector north = WindVector::fromForecast(3, 0);
  EXPECT_NEAR(north.north_mps, -3.0, 1e-12);
}

TEST(Wind, HeadwindLegTakesDistanceOverAirspeedLessWind) {
  const double v = 30.0, w = 6.0, d = 6000.0;
  for (double wind_east : {-w, +w, 0.0}) {  // head, tail, calm
    WindRig rig(test::twoWaypointScenario(d, 0, 0, v, 20), {wind_east, 0.0});
    const LegOutcome leg = rig.sim->flyLeg(rig.start(0.0), *rig.scenario.findWaypoint(2));
    ASSERT_TRUE(leg.ok()) << failureReasonName(leg.failure);
    // The waypoint counts when the track has been flown to its end: d / (V + w_along).
    EXPECT_NEAR(leg.end.t_s, d / (v + wind_east), 1e-3) << "wind east " << wind_east;
    EXPECT_NEAR(leg.end.x_m, d, 1e-3);
  }
}

TEST(Wind, CrabAngleIsAsinOfCrosswindOverHorizontalAirspeed) {
  const double v = 30.0, w = 8.0, d = 5000.0;
  const double crab = std::asin(w / v);
  WindRig rig(test::twoWaypointScenario(0, d, 0, v, 20), {w, 0.0});  // track north, wind toward east
  // Already at the crab heading (north, turned into the wind, i.e. toward the west).
  const LegOutcome leg =
      rig.sim->flyLeg(rig.start(0.5 * std::numbers::pi + crab), *rig.scenario.findWaypoint(2));
  ASSERT_TRUE(leg.ok()) << failureReasonName(leg.failure);
  EXPECT_NEAR(leg.end.heading_rad, 0.5 * std::numbers::pi + crab, 1e-9);
  EXPECT_NEAR(leg.end.x_m, 0.0, 1e-6);  // held the ground track
  EXPECT_NEAR(leg.end.t_s, d / std::sqrt(v * v - w * w), 1e-3);
}

TEST(Wind, ClosedCircuitInSteadyWindCostsMoreEnergyThanInCalmAir) {
  Scenario sc = test::twoWaypointScenario(4000, 0, 0, 30, 25);
  Waypoint b = sc.waypoints[1];
  b.id = 3;
  b.x_m = 4000;
  b.y_m = 4000;
  Waypoint c = b;
  c.id = 4;
  c.x_m = 0;
  sc.waypoints.push_back(b);
  sc.waypoints.push_back(c);
  double calm_charge = 0.0;
  for (const WindVector wind :
       {WindVector{}, WindVector::fromForecast(7, 200), WindVector::fromForecast(7, 45)}) {
    WindRig rig(sc, wind);
    const VehicleState s0 = rig.start(0.0);
    const RouteOutcome r = flyRoute(*rig.sim, sc, s0, {2, 3, 4, 1});
    ASSERT_TRUE(r.ok()) << failureReasonName(r.failure);
    const double charge = s0.battery.q_b - r.end.battery.q_b;
    if (wind.calm()) {
      calm_charge = charge;
    } else {
      EXPECT_GT(charge, calm_charge * 1.01) << "wind " << wind.east_mps << ", " << wind.north_mps;
    }
  }
}

TEST(Wind, TurnsDriftWithTheAirMass) {
  // A U-turn toward a waypoint behind. In the air mass the turn is a circle of radius v^2 / (g tan(phi));
  // over the ground it is that circle carried by the wind: with the drift w (t - t_turn) taken out, the
  // turn's points lie on the circle again, and without doing so they do not.
  const double v = 30.0, bank = 25.0;
  const WindVector w{0.0, 8.0};
  Scenario sc = test::twoWaypointScenario(-4000, 1500, 0, v, bank);
  WindRig rig(sc, w);
  Trajectory tr;
  ASSERT_TRUE(rig.sim->flyLeg(rig.start(0.0), *sc.findWaypoint(2), &tr).ok());
  std::vector<TrajectorySample> turn;
  for (const TrajectorySample& s : tr.samples)
    if (std::abs(s.bank_deg) > 1.0) turn.push_back(s);
  ASSERT_GE(turn.size(), 4u);
  const double r = v * v / (kGravity_mps2 * std::tan(bank * kDeg));
  const TrajectorySample &a = turn.front(), &b = turn[turn.size() / 2], &c = turn.back();
  auto radius = [](double ax, double ay, double bx, double by, double cx, double cy) {
    const double ab = std::hypot(ax - bx, ay - by), bc = std::hypot(bx - cx, by - cy),
                 ca = std::hypot(cx - ax, cy - ay);
    return ab * bc * ca / (2.0 * std::abs((bx - ax) * (cy - ay) - (cx - ax) * (by - ay)));
  };
  auto undrift = [&](const TrajectorySample& s, double& x, double& y) {
    x = s.x_m - w.east_mps * (s.t_s - a.t_s);
    y = s.y_m - w.north_mps * (s.t_s - a.t_s);
  };
  double ax, ay, bx, by, cx, cy;
  undrift(a, ax, ay);
  undrift(b, bx, by);
  undrift(c, cx, cy);
  EXPECT_NEAR(radius(ax, ay, bx, by, cx, cy), r, 0.005 * r);
  EXPECT_GT(std::abs(radius(a.x_m, a.y_m, b.x_m, b.y_m, c.x_m, c.y_m) - r), 0.05 * r);
}

TEST(Wind, AWindTooStrongToMakeHeadwayFailsTheLegWithReasonWind) {
  for (const WindVector wind : {WindVector{-31.0, 0.0}, WindVector{0.0, 35.0}, WindVector{-29.5, 0.0}}) {
    WindRig rig(test::twoWaypointScenario(5000, 0, 0, 30, 20), wind);
    const LegOutcome leg = rig.sim->flyLeg(rig.start(0.0), *rig.scenario.findWaypoint(2));
    EXPECT_EQ(leg.failure, FailureReason::Wind) << wind.east_mps << ", " << wind.north_mps;
  }
}

}  // namespace pdm
