// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The events of a rehearsed flight, typed (docs/mission_loop.md, docs/formats.md#flights-and-campaigns): what
// happened to the truth vehicle (fault onset, waypoint reached, landed, failure), what DX and DM did
// (detection, deviation, replan) and when a new route reached the vehicle. The flight runner records them in
// time order; the JSON Lines log (`pdm fly --log`, loop/flight_log.h) and the station's timeline are both
// written from them. Only mission-time values, never a wall-clock one. Plain data.
#include <string>
#include <variant>
#include <vector>

#include "loop/belief_filter.h"
#include "loop/replan_reason.h"
#include "planning/plan_result.h"
#include "sim/failure_reason.h"

namespace pdm {

struct FaultOnsetEvent {  // the truth: a scheduled fault begins
  double t_s = 0.0;
  int motor = 0;
  double efficiency = 0.0;  // the descriptor's surviving efficiency
  double magnitude = 0.0;   // at onset
  double growth_per_min = 0.0;
  bool operator==(const FaultOnsetEvent&) const = default;
};

struct DetectionEvent {  // DX raised an alarm (loop/fault_detector.h's FaultDiagnosis, judged by the runner)
  double t_s = 0.0;
  int motor = 0;
  double onset_estimate_s = 0.0;
  double magnitude_estimate = 0.0;
  double efficiency_estimate = 0.0;
  double statistic = 0.0;    // the CUSUM at the alarm, in standard deviations
  bool false_alarm = false;  // no truth fault that DX had not found yet had begun by then
  bool operator==(const DetectionEvent&) const = default;
};

struct DeviationEvent {  // the observed telemetry left the stored route's band (loop/deviation_trigger.h)
  double t_s = 0.0;
  std::string quantity;  // "soc", "motor1_temp_c" or "motor2_temp_c"
  double value = 0.0;
  double band_lo = 0.0, band_hi = 0.0;
  double margin = 0.0;
  bool operator==(const DeviationEvent&) const = default;
};

struct ReplanEvent {  // DM decided a route (loop/decision_maker.h's Decision, without its wall time and
                      // calls)
  double t_s = 0.0;
  ReplanReason reason = ReplanReason::FaultDetected;
  double effective_t_s = 0.0;  // when the route reaches the vehicle (the decision plus the latency)
  std::vector<int> route;
  PlanStatus status = PlanStatus::Infeasible;  // the planner's
  bool has_solution = false;
  double predicted_reward = 0.0;
  int failures = 0, allowed = 0, samples = 0;
  BeliefSummary belief;
  bool operator==(const ReplanEvent&) const = default;
};

struct RouteCommandedEvent {  // a decided route reached the vehicle
  double t_s = 0.0;
  std::vector<int> route;
  bool operator==(const RouteCommandedEvent&) const = default;
};

struct WaypointReachedEvent {
  double t_s = 0.0;
  int id = 0;
  bool operator==(const WaypointReachedEvent&) const = default;
};

struct LandedEvent {
  double t_s = 0.0;
  int id = 0;  // where: home (1) or a rally point
  bool operator==(const LandedEvent&) const = default;
};

struct FailureEvent {  // the truth vehicle failed
  double t_s = 0.0;
  FailureReason reason = FailureReason::None;
  bool operator==(const FailureEvent&) const = default;
};

using FlightEvent = std::variant<FaultOnsetEvent, DetectionEvent, DeviationEvent, ReplanEvent,
                                 RouteCommandedEvent, WaypointReachedEvent, LandedEvent, FailureEvent>;

// The mission time of any event.
[[nodiscard]] inline double eventTime(const FlightEvent& e) {
  return std::visit([](const auto& v) { return v.t_s; }, e);
}

}  // namespace pdm
