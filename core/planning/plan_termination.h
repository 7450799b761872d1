// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Why a search ended (docs/api.md): proved optimal, finished its own search, or stopped by which stop
// condition. Read after solve() from the result and the stop condition it was given; a pure function.
#include <string_view>

#include "planning/plan_result.h"
#include "planning/stop_condition.h"

namespace pdm {

enum class PlanTermination { Optimal, Exhausted, TimeLimit, CallLimit, LegLimit, Cancelled };

// A planner that reserves calls ahead of its workers (PF) stops on a call budget before its counters reach
// it: a Stopped result that no condition explains is then CallLimit when `stop` has a call budget, else
// Cancelled.
[[nodiscard]] PlanTermination planTermination(const PlanResult& result, const StopCondition& stop,
                                              bool has_call_budget);

// "optimal", "exhausted", "time", "calls", "legs", "cancelled" (`pdm plan --json` termination).
[[nodiscard]] std::string_view planTerminationName(PlanTermination t);

}  // namespace pdm
