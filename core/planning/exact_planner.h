// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Exact branch and bound over waypoint orders (PLANNING.md section 5), anytime. Depth-first; a node is a
// prefix with its cached end state; a child costs one forward leg and is dropped when that leg fails; the
// return home is simulated only when the node's reward would beat the incumbent; a node or child is cut
// when an admissible upper bound (planning/route_bounds.h) cannot beat the incumbent. Proves the optimum
// when it completes. One solve() at a time per instance.
#include "planning/planner.h"
#include "planning/planner_registry.h"

namespace pdm {

class ExactPlanner : public Planner {
 public:
  enum class Bound { Full, None };  // None: failure pruning and lazy returns only (for tests)
  explicit ExactPlanner(Bound bound = Bound::Full) : bound_(bound) {}

  [[nodiscard]] std::string name() const override { return "exact"; }
  PlanResult solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                   ProgressSink* progress) override;

 private:
  Bound bound_;
};

[[nodiscard]] PlannerInfo exactPlannerInfo();

}  // namespace pdm
