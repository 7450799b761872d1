// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Exact branch and bound over waypoint orders (PLANNING.md sections 5 and 8), anytime. Depth-first; a node
// is a prefix with its cached end state; a child costs one forward leg and is dropped when that leg fails;
// the return home is simulated only when the node's reward would beat the incumbent; a node or child is cut
// when an admissible upper bound (planning/route_bounds.h) on its reward and margin cannot beat the
// incumbent (ties of reward are explored unless the margin bound rules them out). Long searches (planning
// before take-off) switch to the completion table's bounds, and may start from a heuristic's routes.
// Proves the optimum when it completes. One solve() at a time per instance.
#include "planning/planner.h"
#include "planning/planner_registry.h"

namespace pdm {

class ExactPlanner : public Planner {
 public:
  enum class Bound { Full, None };  // None: failure pruning and lazy returns only (for tests)
  enum class Table { Auto, On, Off };
  struct Options {
    Bound bound = Bound::Full;
    // Auto: add the completion table (RouteBounds::Options::completion_table) once the search has visited
    // kTableAfterNodes nodes without finishing — cheap problems never pay for building it; On: from the
    // start; Off: never.
    Table table = Table::Auto;
    // Simulator calls the `anneal` heuristic may spend first to find a good incumbent (0: none).
    long warm_start_calls = 0;
    static constexpr long kTableAfterNodes = 2000;
  };

  explicit ExactPlanner(Bound bound = Bound::Full) { options_.bound = bound; }
  explicit ExactPlanner(const Options& options) : options_(options) {}

  [[nodiscard]] std::string name() const override { return "exact"; }
  PlanResult solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                   ProgressSink* progress) override;

 private:
  Options options_;
};

[[nodiscard]] PlannerInfo exactPlannerInfo();

}  // namespace pdm
