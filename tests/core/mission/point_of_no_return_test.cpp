// SPDX-License-Identifier: GPL-3.0-or-later
// The point of no return: on paper-10's initial route it comes before the predicted failure, a direct
// return from it gets home and one from 10 s later does not; a flight that can always turn home reports
// Always, one that never can reports Never; the state at an instant of a logged flight is the flight's.
#include "mission/point_of_no_return.h"

#include <gtest/gtest.h>

#include "mission/mission_flight.h"
#include "mission/route_no_return.h"
#include "mission/route_prediction.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

struct InitialRoute {
  std::shared_ptr<const ReplanningProblem> problem;
  std::unique_ptr<Simulator> sim;
  std::vector<FlownLeg> legs;
  RouteOutcome outcome;
};

InitialRoute flyInitial(const Scenario& sc) {
  InitialRoute r;
  r.problem = buildReplanningProblem(sc);
  r.sim = r.problem->makeSimulator();
  r.outcome = flyInitialRoute(*r.sim, sc, false, nullptr, &r.legs).outcome;
  return r;
}

bool directReturnGetsHome(InitialRoute& r, double t_s) {
  const VehicleState s = stateOfFlightAt(*r.sim, r.legs, t_s);
  return r.sim->flyLeg(s, r.problem->waypoint(1)).ok();
}

TEST(PointOfNoReturn, Paper10InitialRouteComesBeforeItsFailure) {
  InitialRoute r = flyInitial(test::bundledScenario("paper-10wp"));
  ASSERT_TRUE(r.problem->fault_occurred);
  ASSERT_EQ(r.outcome.failure, FailureReason::Thrust);
  EXPECT_NEAR(r.outcome.failure_time_s, 331.0, 15.0);

  const PointOfNoReturn p = pointOfNoReturnOfInitialRoute(*r.problem);
  ASSERT_EQ(p.kind, PointOfNoReturn::Kind::At);
  EXPECT_GE(p.t_s, r.problem->fault_time_s);
  EXPECT_LE(p.t_s, r.outcome.failure_time_s);
  EXPECT_TRUE(directReturnGetsHome(r, p.t_s)) << "at " << p.t_s << " s";
  const VehicleState at = stateOfFlightAt(*r.sim, r.legs, p.t_s);
  EXPECT_NEAR(at.x_m, p.x_m, 1e-6);
  EXPECT_NEAR(at.y_m, p.y_m, 1e-6);
  // It fails at waypoint 4, where the next climb needs more thrust than the surviving motor has, and turning
  // home works up to there: the point is the failure itself, and 10 s later the aircraft is not flying.
  if (p.t_s + 10.0 < r.outcome.failure_time_s) {
    EXPECT_FALSE(directReturnGetsHome(r, p.t_s + 10.0)) << "10 s later, at " << p.t_s + 10.0 << " s";
  }
}

TEST(PointOfNoReturn, ComesBeforeTheFailureWhenTurningHomeFailsFirst) {
  // On 3, 7, 9, 10, home the return home fails (the motor heats up on the way) some 15 s before the route
  // does: the one route of 120 sampled on paper-10 where the two differ by more than 5 s.
  const auto problem = buildReplanningProblem(test::bundledScenario("paper-10wp"));
  const std::vector<int> route = {3, 7, 9, 10, 1};
  auto sim = problem->makeSimulator();
  std::vector<FlownLeg> legs;
  const RouteOutcome out = flyRoute(*sim, problem->scenario, problem->start, route, nullptr, &legs);
  ASSERT_FALSE(out.ok());
  const PointOfNoReturn p = pointOfNoReturnAfterFault(*problem, route);
  ASSERT_EQ(p.kind, PointOfNoReturn::Kind::At);
  ASSERT_LT(p.t_s + 10.0, out.failure_time_s) << "still flying 10 s later";
  const Waypoint& home = problem->waypoint(1);
  EXPECT_TRUE(sim->flyLeg(stateOfFlightAt(*sim, legs, p.t_s), home).ok());
  EXPECT_FALSE(sim->flyLeg(stateOfFlightAt(*sim, legs, p.t_s + 10.0), home).ok());
}

TEST(PointOfNoReturn, IsFoundToTheResolutionWithFewReturns) {
  InitialRoute r = flyInitial(test::bundledScenario("paper-10wp"));
  const PointOfNoReturn coarse = pointOfNoReturnOfInitialRoute(*r.problem);
  NoReturnOptions fine;
  fine.resolution_s = 0.1;
  const PointOfNoReturn finer = pointOfNoReturnOfInitialRoute(*r.problem, fine);
  ASSERT_EQ(finer.kind, PointOfNoReturn::Kind::At);
  // Both are the last success of a bracket around the same boundary.
  EXPECT_GE(finer.t_s, coarse.t_s - 1e-9);
  EXPECT_LE(finer.t_s - coarse.t_s, 1.0 + 1e-9);
  // One probe per dt from the fault, then a bisection of one dt down to 1 s (3 halvings).
  const double dt = r.problem->sim_options.dt_s;
  EXPECT_LE(coarse.direct_returns, static_cast<long>((coarse.t_s - r.problem->fault_time_s) / dt) + 2 + 3);
}

TEST(PointOfNoReturn, AHealthyFlightCanAlwaysTurnHome) {
  Scenario sc = test::bundledScenario("paper-10wp");
  sc.faults.clear();
  InitialRoute r = flyInitial(sc);
  ASSERT_TRUE(r.outcome.ok()) << "the calibration: the healthy vehicle flies the initial route";
  const PointOfNoReturn p = pointOfNoReturnOfInitialRoute(*r.problem);
  EXPECT_EQ(p.kind, PointOfNoReturn::Kind::Always);
  EXPECT_GT(p.direct_returns, static_cast<long>(r.outcome.end.t_s / r.problem->sim_options.dt_s) - 2)
      << "every dt of the flight probed";
}

TEST(PointOfNoReturn, AFaultTooSevereToFlyHomeHasNone) {
  // Level with home and 8 km out: no glide home, and the surviving motor at 10 % cannot hold level flight.
  Scenario sc = test::twoWaypointScenario(8000, 0, 0, 30, 20);
  MotorFault fault;
  fault.efficiency = 0.1;
  fault.onset.leg_from = 1;
  fault.onset.leg_to = 2;
  fault.onset.fraction = 0.9;
  sc.faults = {fault};
  const auto problem = buildReplanningProblem(sc);
  ASSERT_TRUE(problem->fault_occurred);
  const PointOfNoReturn p = pointOfNoReturnAfterFault(*problem, {1});
  EXPECT_EQ(p.kind, PointOfNoReturn::Kind::Never);
  EXPECT_GE(p.direct_returns, 1);
}

TEST(PointOfNoReturn, TheStateOfAFlightAtAnInstantIsTheFlightsOwn) {
  InitialRoute r = flyInitial(test::bundledScenario("paper-10wp"));
  ASSERT_GE(r.legs.size(), 3u);
  const FlownLeg& second = r.legs[1];
  const VehicleState at_end = stateOfFlightAt(*r.sim, r.legs, second.end.t_s);
  EXPECT_EQ(at_end.t_s, second.end.t_s);
  EXPECT_EQ(at_end.battery.q_b, second.end.battery.q_b);
  // Half-way along a leg, flown again from its start, the state lies between its ends.
  const double mid = 0.5 * (second.start.t_s + second.end.t_s);
  const VehicleState half = stateOfFlightAt(*r.sim, r.legs, mid);
  EXPECT_NEAR(half.t_s, mid, 1e-6);
  EXPECT_LT(half.battery.q_b, second.start.battery.q_b);
  EXPECT_GT(half.battery.q_b, second.end.battery.q_b);
  // At the fault's onset the fault is applied, as the flight applies it.
  const VehicleState at_fault = stateOfFlightAt(*r.sim, r.legs, r.problem->fault_time_s);
  EXPECT_TRUE(at_fault.drive == r.problem->start.drive);
  EXPECT_FALSE(at_fault.drive == r.legs.front().start.drive);
  EXPECT_THROW((void)stateOfFlightAt(*r.sim, r.legs, r.legs.back().end.t_s + 100.0), std::out_of_range);
}

}  // namespace
}  // namespace pdm
