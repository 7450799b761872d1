// SPDX-License-Identifier: GPL-3.0-or-later
// predictRoute: arrivals at every waypoint of a route that gets home, none after the failure of one that
// does not, and agreement with the recorded trajectory.
#include "mission/route_prediction.h"

#include <gtest/gtest.h>

#include "support/test_scenarios.h"

namespace pdm {
namespace {

TEST(RoutePrediction, EveryWaypointOfAFeasibleRouteHasAnArrival) {
  // No fault: the route is flown from take-off.
  const Scenario sc = test::twoWaypointScenario(1500, 2500, 300, 30, 20);
  const auto problem = buildReplanningProblem(sc);
  const RoutePrediction p = predictRoute(*problem, {2, 1});
  ASSERT_TRUE(p.outcome.ok()) << failureReasonName(p.outcome.failure);
  ASSERT_EQ(p.arrivals.size(), 2u);
  for (const WaypointArrival& a : p.arrivals) {
    ASSERT_TRUE(a.t_s && a.soc && a.motor_temp_c);
    EXPECT_GT(*a.soc, 0.0);
    EXPECT_LE(*a.soc, 1.0);
    EXPECT_GT(*a.motor_temp_c, 0.0);
  }
  EXPECT_GT(*p.arrivals[0].t_s, problem->start.t_s);
  EXPECT_GT(*p.arrivals[1].t_s, *p.arrivals[0].t_s);
  EXPECT_LT(*p.arrivals[1].soc, *p.arrivals[0].soc) << "the pack discharges";
  EXPECT_NEAR(*p.arrivals[1].t_s, p.outcome.end.t_s, 1e-9) << "home is the last arrival";
}

TEST(RoutePrediction, ArrivalsMatchTheRecordedSamples) {
  const Scenario sc = test::twoWaypointScenario(1500, 2500, 300, 30, 20);
  const RoutePrediction p = predictRoute(*buildReplanningProblem(sc), {2, 1});
  ASSERT_TRUE(p.arrivals[0].t_s);
  bool found = false;
  for (const TrajectorySample& s : p.trajectory.samples) {
    if (std::abs(s.t_s - *p.arrivals[0].t_s) > 1e-9) continue;
    found = true;
    EXPECT_DOUBLE_EQ(*p.arrivals[0].soc, s.soc);
    EXPECT_DOUBLE_EQ(*p.arrivals[0].motor_temp_c, std::max(s.motor1_temp_c, s.motor2_temp_c));
  }
  EXPECT_TRUE(found) << "a sample is recorded at the arrival";
}

TEST(RoutePrediction, AFailingRouteKeepsOnlyTheArrivalsBeforeTheFailure) {
  // Waypoint 3 is 800 km away: a battery or motor limit ends the flight long before.
  Scenario sc = test::twoWaypointScenario(1500, 2500, 300, 30, 20);
  Waypoint far = sc.waypoints.back();
  far.id = 3;
  far.x_m = 800000;
  sc.waypoints.push_back(far);
  const RoutePrediction p = predictRoute(*buildReplanningProblem(sc), {2, 3, 1});
  ASSERT_FALSE(p.outcome.ok());
  EXPECT_NE(p.outcome.failure, FailureReason::NotHome) << "a physical limit, not a missed waypoint";
  ASSERT_EQ(p.arrivals.size(), 3u);
  ASSERT_TRUE(p.arrivals[0].t_s.has_value());
  EXPECT_GT(p.outcome.failure_time_s, *p.arrivals[0].t_s);
  EXPECT_FALSE(p.arrivals[1].t_s.has_value());
  EXPECT_FALSE(p.arrivals[2].soc.has_value());
}

TEST(RoutePrediction, AnOutputIntervalOverridesTheScenariosAndKeepsTheArrivals) {
  const Scenario sc = test::twoWaypointScenario(1500, 2500, 300, 30, 20);
  const auto problem = buildReplanningProblem(sc);
  const RoutePrediction coarse = predictRoute(*problem, {2, 1});
  const RoutePrediction dense = predictRoute(*problem, {2, 1}, sc.simulation.dt_s / 5.0);
  ASSERT_TRUE(coarse.outcome.ok() && dense.outcome.ok());
  EXPECT_GT(dense.trajectory.samples.size(), 3 * coarse.trajectory.samples.size());
  for (std::size_t i = 0; i < coarse.arrivals.size(); ++i)
    EXPECT_NEAR(*dense.arrivals[i].t_s, *coarse.arrivals[i].t_s, 1.0) << "the same flight, sampled densely";
  EXPECT_EQ(predictRoute(*problem, {2, 1}, 0.0).trajectory.samples.size(), coarse.trajectory.samples.size());
}

}  // namespace
}  // namespace pdm
