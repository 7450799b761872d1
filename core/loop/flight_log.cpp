// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/flight_log.h"

namespace pdm {

using J = nlohmann::ordered_json;

void FlightLog::add(const J& j) {
  if (enabled_) lines_.push_back(j.dump());
}

J FlightLog::belief(const BeliefSummary& b) {
  return {{"soc_mean", b.soc_mean},
          {"soc_sd", b.soc_sd},
          {"battery_temp_c", b.battery_temp_c},
          {"motor1_temp_c", b.motor1_temp_c},
          {"motor2_temp_c", b.motor2_temp_c},
          {"efficiency_mean", b.efficiency_mean},
          {"efficiency_sd", b.efficiency_sd},
          {"ess", b.ess}};
}

void FlightLog::truthEvent(const TruthEvent& e) {
  switch (e.type) {
    case TruthEvent::Type::FaultOnset:
      add({{"type", "fault_onset"},
           {"t_s", e.t_s},
           {"motor", e.id},
           {"efficiency", e.efficiency},
           {"magnitude", e.magnitude},
           {"growth_per_min", e.growth_per_min}});
      break;
    case TruthEvent::Type::WaypointReached:
      add({{"type", "waypoint_reached"}, {"t_s", e.t_s}, {"id", e.id}});
      break;
    case TruthEvent::Type::Landed:
      add({{"type", "landed"}, {"t_s", e.t_s}, {"id", e.id}});
      break;
    case TruthEvent::Type::Failure:
      add({{"type", "failure"}, {"t_s", e.t_s}, {"reason", std::string(failureReasonName(e.reason))}});
      break;
  }
}

void FlightLog::detection(const FaultDiagnosis& d, bool false_alarm) {
  add({{"type", "detection"},
       {"t_s", d.t_s},
       {"motor", d.motor},
       {"onset_estimate_s", d.onset_estimate_s},
       {"magnitude_estimate", d.magnitude_estimate},
       {"efficiency_estimate", d.efficiency_estimate},
       {"statistic", d.statistic},
       {"false_alarm", false_alarm}});
}

void FlightLog::deviation(const DeviationFiring& f) {
  add({{"type", "deviation"},
       {"t_s", f.t_s},
       {"quantity", f.quantity},
       {"value", f.value},
       {"band", {f.band_lo, f.band_hi}},
       {"margin", f.margin}});
}

void FlightLog::replan(const Decision& d, double effective_s) {
  // planner_wall_s stays out (a wall-clock value would make two runs of one seed differ), and so do the
  // planner's call counters, which a parallel evaluator's cache may shift with the thread count.
  add({{"type", "replan"},
       {"t_s", d.t_s},
       {"reason", d.reason},
       {"effective_t_s", effective_s},
       {"route", d.route},
       {"status", std::string(planStatusName(d.status))},
       {"has_solution", d.has_solution},
       {"predicted_reward", d.predicted_reward},
       {"failures", d.failures},
       {"allowed", d.allowed},
       {"samples", d.samples},
       {"belief", belief(d.belief)}});
}

void FlightLog::routeCommanded(double t_s, const std::vector<int>& route) {
  add({{"type", "route_commanded"}, {"t_s", t_s}, {"route", route}});
}

}  // namespace pdm
