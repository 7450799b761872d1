// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/flight_log.h"

#include <nlohmann/json.hpp>

namespace pdm {
namespace {

using J = nlohmann::ordered_json;

J belief(const BeliefSummary& b) {
  return {{"soc_mean", b.soc_mean},
          {"soc_sd", b.soc_sd},
          {"battery_temp_c", b.battery_temp_c},
          {"motor1_temp_c", b.motor1_temp_c},
          {"motor2_temp_c", b.motor2_temp_c},
          {"efficiency_mean", b.efficiency_mean},
          {"efficiency_sd", b.efficiency_sd},
          {"ess", b.ess}};
}

// One overload per event type; the keys and their order are the contract of docs/formats.md.
J toJson(const FaultOnsetEvent& e) {
  return {{"type", "fault_onset"},    {"t_s", e.t_s},
          {"motor", e.motor},         {"efficiency", e.efficiency},
          {"magnitude", e.magnitude}, {"growth_per_min", e.growth_per_min}};
}

J toJson(const DetectionEvent& e) {
  return {{"type", "detection"},
          {"t_s", e.t_s},
          {"motor", e.motor},
          {"onset_estimate_s", e.onset_estimate_s},
          {"magnitude_estimate", e.magnitude_estimate},
          {"efficiency_estimate", e.efficiency_estimate},
          {"statistic", e.statistic},
          {"false_alarm", e.false_alarm}};
}

J toJson(const DeviationEvent& e) {
  return {{"type", "deviation"},
          {"t_s", e.t_s},
          {"quantity", e.quantity},
          {"value", e.value},
          {"band", {e.band_lo, e.band_hi}},
          {"margin", e.margin}};
}

J toJson(const ReplanEvent& e) {
  // The planner's wall time and call counters are not in the event: a wall-clock value would make two runs
  // of one seed differ, and a parallel evaluator's cache may shift the counters with the thread count.
  return {{"type", "replan"},
          {"t_s", e.t_s},
          {"reason", replanReasonName(e.reason)},
          {"effective_t_s", e.effective_t_s},
          {"route", e.route},
          {"status", std::string(planStatusName(e.status))},
          {"has_solution", e.has_solution},
          {"predicted_reward", e.predicted_reward},
          {"failures", e.failures},
          {"allowed", e.allowed},
          {"samples", e.samples},
          {"belief", belief(e.belief)}};
}

J toJson(const RouteCommandedEvent& e) {
  return {{"type", "route_commanded"}, {"t_s", e.t_s}, {"route", e.route}};
}

J toJson(const WaypointReachedEvent& e) {
  return {{"type", "waypoint_reached"}, {"t_s", e.t_s}, {"id", e.id}};
}

J toJson(const LandedEvent& e) {
  return {{"type", "landed"}, {"t_s", e.t_s}, {"id", e.id}};
}

J toJson(const FailureEvent& e) {
  return {{"type", "failure"}, {"t_s", e.t_s}, {"reason", failureReasonName(e.reason)}};
}

}  // namespace

std::string flightLogLine(const FlightEvent& event) {
  return std::visit([](const auto& e) { return toJson(e).dump(); }, event);
}

std::vector<std::string> flightLogLines(const std::vector<FlightEvent>& events) {
  std::vector<std::string> out;
  out.reserve(events.size());
  for (const FlightEvent& e : events) out.push_back(flightLogLine(e));
  return out;
}

std::string flightLogText(const std::vector<FlightEvent>& events) {
  std::string out;
  for (const FlightEvent& e : events) out += flightLogLine(e) + "\n";
  return out;
}

}  // namespace pdm
