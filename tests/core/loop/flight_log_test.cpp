// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON Lines log (docs/formats.md#flights-and-campaigns) written from the typed events: one known line
// per event type, keys in the contract's order, numbers in their shortest round-trip form.
#include "loop/flight_log.h"

#include <gtest/gtest.h>

#include "loop/mission_outcome.h"

namespace pdm {
namespace {

TEST(FlightLog, EachEventTypeGivesItsKnownLine) {
  BeliefSummary b;
  b.soc_mean = 0.5;
  b.soc_sd = 0.01;
  b.battery_temp_c = 30.25;
  b.motor1_temp_c = 40.0;
  b.motor2_temp_c = 45.5;
  b.motor1_temp_sd_c = 9.0;  // not in the log
  b.efficiency_mean = 0.4;
  b.efficiency_sd = 0.05;
  b.ess = 87.5;
  const std::vector<std::pair<FlightEvent, std::string>> cases = {
      {FaultOnsetEvent{12.5, 2, 0.4, 1.0, 0.0},
       R"({"type":"fault_onset","t_s":12.5,"motor":2,"efficiency":0.4,"magnitude":1.0,"growth_per_min":0.0})"},
      {DetectionEvent{13.25, 2, 12.0, 0.9, 0.45, 7.5, true},
       R"({"type":"detection","t_s":13.25,"motor":2,"onset_estimate_s":12.0,"magnitude_estimate":0.9,)"
       R"("efficiency_estimate":0.45,"statistic":7.5,"false_alarm":true})"},
      {DeviationEvent{300.0, "soc", 0.31, 0.35, 0.6, 0.02},
       R"({"type":"deviation","t_s":300.0,"quantity":"soc","value":0.31,"band":[0.35,0.6],"margin":0.02})"},
      {ReplanEvent{
           13.25, ReplanReason::Deviation, 15.25, {4, 5, 1}, PlanStatus::Optimal, true, 123.5, 2, 5, 100, b},
       R"({"type":"replan","t_s":13.25,"reason":"deviation","effective_t_s":15.25,"route":[4,5,1],)"
       R"("status":"optimal","has_solution":true,"predicted_reward":123.5,"failures":2,"allowed":5,)"
       R"("samples":100,"belief":{"soc_mean":0.5,"soc_sd":0.01,"battery_temp_c":30.25,"motor1_temp_c":40.0,)"
       R"("motor2_temp_c":45.5,"efficiency_mean":0.4,"efficiency_sd":0.05,"ess":87.5}})"},
      {RouteCommandedEvent{15.25, {4, 5, 1}}, R"({"type":"route_commanded","t_s":15.25,"route":[4,5,1]})"},
      {WaypointReachedEvent{100.125, 4}, R"({"type":"waypoint_reached","t_s":100.125,"id":4})"},
      {LandedEvent{900.0, 1}, R"({"type":"landed","t_s":900.0,"id":1})"},
      {FailureEvent{640.5, FailureReason::MotorTemperature},
       R"({"type":"failure","t_s":640.5,"reason":"motor_temperature"})"},
  };
  std::vector<FlightEvent> events;
  std::string text;
  for (const auto& [event, line] : cases) {
    EXPECT_EQ(flightLogLine(event), line);
    events.push_back(event);
    text += line + "\n";
  }
  EXPECT_EQ(flightLogText(events), text) << "one line per event, each ending in a newline";
  ASSERT_EQ(flightLogLines(events).size(), cases.size());
  EXPECT_EQ(flightLogLines(events).back(), cases.back().second);
  EXPECT_EQ(flightLogText({}), "");
}

TEST(FlightLog, ReasonsAndOutcomesHaveTheirFileNames) {
  EXPECT_EQ(replanReasonName(ReplanReason::FaultDetected), "fault_detected");
  EXPECT_EQ(replanReasonName(ReplanReason::Deviation), "deviation");
  EXPECT_EQ(missionOutcomeName(MissionOutcome::home()), "home");
  EXPECT_EQ(missionOutcomeName(MissionOutcome::rally()), "rally");
  EXPECT_EQ(missionOutcomeName(MissionOutcome::failed(FailureReason::Thrust)), "thrust");
  for (const MissionOutcome o :
       {MissionOutcome::home(), MissionOutcome::rally(), MissionOutcome::failed(FailureReason::None),
        MissionOutcome::failed(FailureReason::EndOfDischarge), MissionOutcome::failed(FailureReason::Budget)})
    EXPECT_EQ(parseMissionOutcome(missionOutcomeName(o)), o) << missionOutcomeName(o);
  EXPECT_FALSE(parseMissionOutcome("landed").has_value());
  EXPECT_FALSE(parseMissionOutcome("").has_value());
  EXPECT_TRUE(MissionOutcome::rally().landed());
  EXPECT_FALSE(MissionOutcome::failed(FailureReason::Stall).landed());
}

}  // namespace
}  // namespace pdm
