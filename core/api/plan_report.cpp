// SPDX-License-Identifier: GPL-3.0-or-later
// The plain parts of the planning API: the request's checks, the names, the one-line summary and the JSON of
// `pdm plan --json`.
#include <nlohmann/json.hpp>
#include <sstream>

#include "api/api_support.h"
#include "io/number_text.h"
#include "pdm/plan.h"

namespace pdm::api {

void PlanRequest::validate() const {
  (void)scenario.data();  // ConfigurationError when empty
  if (time_limit_s) require(*time_limit_s > 0.0, "time_limit_s", "must be > 0");
  if (max_calls) require(*max_calls >= 1, "max_calls", "must be >= 1");
  if (max_legs) require(*max_legs >= 1, "max_legs", "must be >= 1");
  if (risk) require(*risk > 0.0 && *risk < 1.0, "risk", "must be in (0, 1)");
  if (samples) require(*samples >= 1 && *samples <= 1000000, "samples", "must be in [1, 1000000]");
  if (eval_samples)
    require(*eval_samples >= 1 && *eval_samples <= 1000000, "eval_samples", "must be in [1, 1000000]");
  require(threads >= 0, "threads", "must be >= 0 (0: the machine's)");
}

const char* terminationName(Termination t) noexcept {
  switch (t) {
    case Termination::Optimal:
      return "optimal";
    case Termination::Exhausted:
      return "exhausted";
    case Termination::TimeLimit:
      return "time";
    case Termination::CallLimit:
      return "calls";
    case Termination::LegLimit:
      return "legs";
    case Termination::Cancelled:
      return "cancelled";
  }
  return "cancelled";
}

const char* planStatusName(PlanStatus s) noexcept {
  switch (s) {
    case PlanStatus::Optimal:
      return "optimal";
    case PlanStatus::Feasible:
      return "feasible";
    case PlanStatus::Infeasible:
      return "infeasible";
    case PlanStatus::Stopped:
      return "stopped";
  }
  return "stopped";
}

std::string PlanReport::summary() const {
  std::ostringstream out;
  out << planner << ": " << planStatusName(status);
  switch (termination) {
    case Termination::TimeLimit:
      out << " by the time limit";
      break;
    case Termination::CallLimit:
      out << " by the call budget";
      break;
    case Termination::LegLimit:
      out << " by the leg budget";
      break;
    case Termination::Cancelled:
      out << " by a cancel";
      break;
    case Termination::Optimal:
    case Termination::Exhausted:
      break;
  }
  if (has_solution)
    out << ", route " << idListText(route) << ", reward " << shortestNumber(reward);
  else
    out << ", no route gets home";
  out << " (" << calls << " calls, " << fixedNumber(wall_s, 2) << " s)";
  return out.str();
}

std::string toJson(const PlanReport& r, int indent) {
  using J = nlohmann::json;
  J j;
  j["planner"] = r.planner;
  j["status"] = planStatusName(r.status);
  j["termination"] = terminationName(r.termination);
  j["route"] = r.route;
  j["reward"] = r.reward;
  j["visited"] = r.visited;
  j["calls"] = r.calls;
  j["calls_unique"] = r.calls_unique;
  j["legs"] = r.legs;
  j["legs_uncached"] = r.legs_uncached;
  j["integrator_steps"] = r.integrator_steps;
  j["wall_s"] = r.wall_s;
  j["energy_index_end"] = r.best ? J(r.best->energy_index_end) : J(nullptr);
  j["health_index_end"] = r.best ? J(r.best->health_index_end) : J(nullptr);
  if (r.risk) {
    j["risk"] = r.risk->risk;
    j["samples"] = r.risk->samples;
    j["seed"] = r.risk->seed;
    j["failures"] = r.risk->failures ? J(*r.risk->failures) : J(nullptr);
    j["allowed"] = r.risk->allowed;
    j["p_failure"] = r.risk->p_failure ? J(*r.risk->p_failure) : J(nullptr);
  }
  if (r.risk || r.eval_requested)
    j["eval"] = r.eval ? J{{"samples", r.eval->samples},
                           {"failures", r.eval->failures},
                           {"p_failure", r.eval->p_failure},
                           {"p_failure_upper", r.eval->p_failure_upper}}
                       : J(nullptr);
  return j.dump(indent);
}

}  // namespace pdm::api
