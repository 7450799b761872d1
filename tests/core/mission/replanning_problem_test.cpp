// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/replanning_problem.h"

#include <gtest/gtest.h>

#include "mission/mission_flight.h"
#include "support/test_scenarios.h"

namespace pdm {

TEST(ReplanningProblem, StartsAtTheFaultOnsetOnLegTwoToThree) {
  const Scenario sc = test::bundledScenario("paper-10wp");
  const auto problem = buildReplanningProblem(sc);
  ASSERT_TRUE(problem->fault_occurred);
  EXPECT_EQ(problem->start.visited, (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(problem->start.reward, 41.0 + 52.0);
  EXPECT_EQ(problem->candidates, (std::vector<int>{3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_DOUBLE_EQ(problem->start.drive.motor2_share, 0.0);   // motor 2 has failed
  EXPECT_DOUBLE_EQ(problem->start.drive.efficiency, 0.4);

  // The onset is the scenario's fraction of the 2 -> 3 leg's flight time.
  auto model = std::make_shared<const VehicleModel>(sc.vehicle, sc.home.alt_amsl_m);
  Simulator sim(model, simulatorOptions(sc));
  const VehicleState at1 = sim.missionStart(*sc.findWaypoint(1), *sc.findWaypoint(2));
  const LegOutcome to2 = sim.flyLeg(at1, *sc.findWaypoint(2));
  ASSERT_TRUE(to2.ok());
  const double leg_time = sim.planLeg(to2.end, *sc.findWaypoint(3)).duration_s;
  const double fraction = sc.faults.front().onset.fraction;
  EXPECT_NEAR(problem->fault_time_s, to2.end.t_s + fraction * leg_time, 1e-6);
  EXPECT_NEAR(problem->start.t_s, problem->fault_time_s, 1e-9);
  ASSERT_FALSE(problem->pre_fault.events.empty());
  EXPECT_EQ(problem->pre_fault.events.back().type, TrajectoryEvent::Type::FaultOnset);
}

TEST(ReplanningProblem, TimeOnsetFaultStartsReplanningThen) {
  Scenario sc = test::bundledScenario("paper-07wp");
  sc.faults.front().onset = {FaultOnset::Kind::Time, 0, 0, 0.0, 120.0};
  const auto problem = buildReplanningProblem(sc);
  ASSERT_TRUE(problem->fault_occurred);
  EXPECT_NEAR(problem->start.t_s, 120.0, 1e-9);
}

TEST(ReplanningProblem, WithoutFaultsTheWholeMissionIsReplanned) {
  Scenario sc = test::bundledScenario("paper-07wp");
  sc.faults.clear();
  const auto problem = buildReplanningProblem(sc);
  EXPECT_FALSE(problem->fault_occurred);
  EXPECT_DOUBLE_EQ(problem->start.t_s, 0.0);
  EXPECT_EQ(problem->candidates.size(), 6u);
}

}  // namespace pdm
