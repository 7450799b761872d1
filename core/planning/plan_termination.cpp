// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/plan_termination.h"

namespace pdm {

PlanTermination planTermination(const PlanResult& r, const StopCondition& stop, bool has_call_budget) {
  if (r.status == PlanStatus::Optimal) return PlanTermination::Optimal;
  if (r.status != PlanStatus::Stopped) return PlanTermination::Exhausted;
  switch (stop.reason(r.counters)) {
    case StopReason::Requested:
      return PlanTermination::Cancelled;
    case StopReason::Calls:
      return PlanTermination::CallLimit;
    case StopReason::Legs:
      return PlanTermination::LegLimit;
    case StopReason::Time:
      return PlanTermination::TimeLimit;
    case StopReason::None:
      break;
  }
  return has_call_budget ? PlanTermination::CallLimit : PlanTermination::Cancelled;
}

std::string_view planTerminationName(PlanTermination t) {
  switch (t) {
    case PlanTermination::Optimal:
      return "optimal";
    case PlanTermination::Exhausted:
      return "exhausted";
    case PlanTermination::TimeLimit:
      return "time";
    case PlanTermination::CallLimit:
      return "calls";
    case PlanTermination::LegLimit:
      return "legs";
    case PlanTermination::Cancelled:
      return "cancelled";
  }
  return "cancelled";
}

}  // namespace pdm
