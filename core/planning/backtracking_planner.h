// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Backtracking search (paper Algorithm 1, docs/planning.md section 3). Depth-first over waypoint orders; every
// node is one simulator call of prefix + home. Paper mode (`bt`) backtracks when that call fails, prefix or
// return leg; `bt-safe` backtracks only when the prefix itself fails, so it is exact for any simulator
// (a cooling detour can rescue a prefix whose direct return fails). Strict '>' keeps the first of equals.
#include "planning/planner.h"
#include "planning/planner_registry.h"

namespace pdm {

class BacktrackingPlanner : public Planner {
 public:
  enum class Pruning { OnCallFailure, OnPrefixFailure };
  explicit BacktrackingPlanner(Pruning pruning) : pruning_(pruning) {}

  [[nodiscard]] std::string name() const override {
    return pruning_ == Pruning::OnCallFailure ? "bt" : "bt-safe";
  }
  PlanResult solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                   ProgressSink* progress) override;

 private:
  Pruning pruning_;
};

[[nodiscard]] PlannerInfo backtrackingPlannerInfo();
[[nodiscard]] PlannerInfo safeBacktrackingPlannerInfo();

}  // namespace pdm
