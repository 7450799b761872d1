// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The planner interface (docs/planning.md section 7): solve() takes the replanning problem, a stop condition and
// an optional progress sink, and returns a PlanResult. Every planner is anytime: stopped early it returns
// the best feasible route found so far with status Stopped. A planner never sees the physics, only a
// RouteEvaluator; it never touches Qt. One solve() at a time per instance; instances are cheap.
#include <memory>
#include <string>

#include "mission/replanning_problem.h"
#include "planning/plan_result.h"
#include "planning/progress_sink.h"
#include "planning/stop_condition.h"

namespace pdm {

class Planner {
 public:
  virtual ~Planner() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  virtual PlanResult solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                           ProgressSink* progress) = 0;
};

}  // namespace pdm
