// SPDX-License-Identifier: GPL-3.0-or-later
// The leg table: one row per leg, the rows' energies and durations add up to the route's, the lowest
// row margin is the route's margin; logging the legs changes no result; the pack's energy drop exceeds
// what it delivers at its terminals by its own losses only; the CSV has the contract's header.
#include "mission/leg_table.h"

#include <gtest/gtest.h>

#include <sstream>

#include "io/leg_csv.h"
#include "mission/mission_flight.h"
#include "mission/route_prediction.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

// The exact planner's route on paper-10 (docs/benchmarks.md).
const std::vector<int> kPaper10Route = {4, 8, 9, 7, 1};

TEST(LegTable, RowsOfARouteAddUpToTheRoute) {
  const auto problem = buildReplanningProblem(test::bundledScenario("paper-10wp"));
  const RoutePrediction p = predictRoute(*problem, kPaper10Route);
  ASSERT_TRUE(p.outcome.ok()) << failureReasonName(p.outcome.failure);
  const std::vector<LegRow> rows = legTable(*problem->model, p.legs);
  ASSERT_EQ(rows.size(), kPaper10Route.size());
  EXPECT_FALSE(rows.front().from_id.has_value()) << "the first leg leaves the fault point";
  double energy_wh = 0.0, duration_s = 0.0, margin = 1.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const LegRow& r = rows[i];
    EXPECT_EQ(r.to_id, kPaper10Route[i]);
    if (i > 0) {
      EXPECT_EQ(r.from_id, kPaper10Route[i - 1]);
    }
    ASSERT_TRUE(r.arrived());
    ASSERT_TRUE(r.soc_arrival && r.motor_temp_arrival_c);
    EXPECT_GT(r.energy_wh, 0.0);
    EXPECT_GT(r.duration_s, 0.0);
    if (i > 0) {
      EXPECT_LT(*r.soc_arrival, *rows[i - 1].soc_arrival);
    }
    energy_wh += r.energy_wh;
    duration_s += r.duration_s;
    margin = std::min(margin, r.margin);
  }
  const double route_wh = energyUsedWh(*problem->model, problem->start, p.outcome.end);
  EXPECT_NEAR(energy_wh, route_wh, 1e-9 * route_wh);
  EXPECT_NEAR(duration_s, p.outcome.end.t_s - problem->start.t_s, 1e-9);
  EXPECT_DOUBLE_EQ(margin, p.outcome.end.min_margin) << "the lowest leg is the route's margin";
  EXPECT_DOUBLE_EQ(*rows.back().soc_arrival, problem->model->battery().soc(p.outcome.end.battery.q_b));
}

TEST(LegTable, ThePacksEnergyDropIsItsTerminalEnergyPlusItsLosses) {
  const auto problem = buildReplanningProblem(test::bundledScenario("paper-10wp"));
  const RoutePrediction p = predictRoute(*problem, kPaper10Route);
  ASSERT_TRUE(p.outcome.ok());
  // Terminal energy from the recorded samples: V I is the segment's electrical power, constant on a
  // constant-speed segment, and the interval before a sample is flown on that sample's segment.
  double terminal_j = 0.0;
  const auto& s = p.trajectory.samples;
  for (std::size_t i = 1; i < s.size(); ++i)
    terminal_j += s[i].voltage_v * s[i].current_a * (s[i].t_s - s[i - 1].t_s);
  const double terminal_wh = terminal_j / 3600.0;
  const double drop_wh = energyUsedWh(*problem->model, problem->start, p.outcome.end);
  EXPECT_GT(drop_wh, terminal_wh);
  EXPECT_LT(drop_wh, 1.08 * terminal_wh) << "resistive losses of a few per cent of the power";
}

TEST(LegTable, LoggingTheLegsChangesNoResult) {
  const auto problem = buildReplanningProblem(test::bundledScenario("paper-10wp"));
  auto a = problem->makeSimulator(), b = problem->makeSimulator();
  std::vector<FlownLeg> legs;
  const RouteOutcome plain = flyRoute(*a, problem->scenario, problem->start, kPaper10Route);
  const RouteOutcome logged = flyRoute(*b, problem->scenario, problem->start, kPaper10Route, nullptr, &legs);
  EXPECT_EQ(legs.size(), kPaper10Route.size());
  EXPECT_EQ(plain.end.t_s, logged.end.t_s);
  EXPECT_EQ(plain.end.battery.q_b, logged.end.battery.q_b);
  EXPECT_EQ(plain.end.motor1_temp_k, logged.end.motor1_temp_k);
  EXPECT_EQ(plain.end.min_margin, logged.end.min_margin);
  EXPECT_EQ(plain.end.reward, logged.end.reward);
}

TEST(LegTable, TheInitialRouteFromTakeOffEndsWithItsFailingLeg) {
  const Scenario sc = test::bundledScenario("paper-10wp");
  const auto problem = buildReplanningProblem(sc);
  auto sim = problem->makeSimulator();
  std::vector<FlownLeg> legs;
  const RouteOutcome out = flyInitialRoute(*sim, sc, false, nullptr, &legs).outcome;
  ASSERT_FALSE(out.ok());
  const std::vector<LegRow> rows = legTable(*problem->model, legs);
  ASSERT_GE(rows.size(), 2u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].from_id, sc.initial_route[i]);
    EXPECT_EQ(rows[i].to_id, sc.initial_route[i + 1]);
    EXPECT_EQ(rows[i].arrived(), i + 1 < rows.size());
  }
  EXPECT_EQ(rows.back().failure, out.failure);
  EXPECT_FALSE(rows.back().soc_arrival.has_value());
  EXPECT_DOUBLE_EQ(rows.back().end_t_s, out.failure_time_s);
  double energy_wh = 0.0;
  for (const LegRow& r : rows) energy_wh += r.energy_wh;
  const double route_wh = energyUsedWh(*problem->model, legs.front().start, out.end);
  EXPECT_NEAR(energy_wh, route_wh, 1e-9 * route_wh);
}

TEST(LegCsv, HasTheContractHeaderAndEmptyCellsForWhatIsNotThere) {
  LegRow fault_leg;
  fault_leg.to_id = 4;
  fault_leg.duration_s = 120.5;
  fault_leg.energy_wh = 40.25;
  fault_leg.soc_arrival = 0.5;
  fault_leg.motor_temp_arrival_c = 61;
  fault_leg.margin = 0.125;
  LegRow failed;
  failed.from_id = 4;
  failed.to_id = 8;
  failed.duration_s = 30;
  failed.energy_wh = 10;
  failed.failure = FailureReason::Thrust;
  failed.margin = 0.0625;
  std::ostringstream out;
  writeLegCsv({fault_leg, failed}, out);
  EXPECT_EQ(out.str(),
            "from,to,duration_s,energy_wh,soc_arrival,motor_temp_arrival_c,margin\n"
            ",4,120.5,40.25,0.5,61,0.125\n"
            "4,8,30,10,,,0.0625\n");
}

}  // namespace
}  // namespace pdm
