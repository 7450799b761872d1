// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Exact branch and bound over waypoint orders (docs/planning.md), anytime. Depth-first; a node
// is a prefix with its cached end state; a child costs one forward leg and is dropped when that leg fails;
// the return home is simulated only when the node's reward would beat the incumbent; a node or child is cut
// when an admissible upper bound (planning/route_bounds.h) on its reward and margin cannot beat the
// incumbent (ties of reward are explored unless the margin bound rules them out). Before take-off it adds
// the completion table's bounds and starts from the `alns` heuristic's best route.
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
    // The completion table (RouteBounds::Options::completion_table): Auto when planning before take-off
    // (long routes, energy binds), On always, Off never.
    Table table = Table::Auto;
    // The `alns` heuristic first, for an incumbent that cuts from the first node: Auto before take-off,
    // On always, Off never; with at most warm_start_calls simulator calls (deterministic: seed 1).
    Table warm_start = Table::Auto;
    long warm_start_calls = 400;
    int threads = 0;         // worker threads of the warm start and of the table (0: every hardware thread)
    int table_sectors = 24;  // heading sectors of the table, at most (SectorCompletionTable::Options)
    long table_mb = 256;     // the table's memory cap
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
