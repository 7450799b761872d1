// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Admissible bounds on what a search node can still reach (docs/planning.md section 5, docs/planning.md), as
// every rung of the model ladder supplies them (mission/flight_model.h): the simulator's energy and heat
// relaxations (planning/route_bounds.h), the kinematic point's linear-programming relaxation
// (planning/kinematic_bounds.h). Planners see only this interface. Implementations are immutable after
// construction and thread-safe.
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "sim/vehicle_state.h"

namespace pdm {

struct NodeBounds {
  // >= the reward of every feasible route through the node (its own reward included); -inf: none exists.
  double upper_bound = 0.0;
  // False when the node's direct route to the end certainly fails (so it need not be evaluated).
  bool home_reachable = true;
  // The same per terminal of the problem (ReplanningProblem::terminals; [0] is home, or a kinematic
  // scenario's end); empty: all true.
  std::vector<bool> terminal_reachable;
  // Per entry of `unvisited`: >= the reward of every feasible route whose next waypoint is that one,
  // before its leg is flown; -inf when that leg cannot be flown or cannot be afforded.
  std::vector<double> child_bound;
  // >= the margin (planning/route_score.h) of every feasible route through the node whose reward equals
  // upper_bound; likewise per child (empty: +inf each), and of the node's direct route to the end.
  double margin_bound = std::numeric_limits<double>::infinity();
  std::vector<double> child_margin_bound;
  double home_margin_bound = std::numeric_limits<double>::infinity();
};

// What a planner may ask of the bounds it builds; a rung uses what applies to it.
struct BoundOptions {
  // Spend more on each bound, for a search that must prove (the exact planner before take-off, where
  // routes are long): the simulator rung adds its completion table when the problem allows it and it fits
  // `table_max_bytes`, with at most `table_sectors` heading sectors; the kinematic rung its linear program.
  bool strong = false;
  int table_sectors = 24;
  std::size_t table_max_bytes = std::size_t{64} << 20;
  int threads = 1;  // to build with (the bounds never depend on it)
  // The simulator rung: bound the first leg out of a node's state as a leg out of a waypoint at the state's
  // position and speed (LegCostBound::profileFromPoint), without planning it in the wind: looser, and a
  // fraction of the cost. For the per-sample bounds of risk-aware planning (docs/uncertainty.md section 5).
  bool point_first_legs = false;
  // Asked between the steps of a long bound evaluation (the kinematic rung's LP branch and bound and its
  // cut loop), so that a planner's deadline or a Cancel is kept inside one evaluation: a bound cut short
  // is the weaker bound it had reached, still admissible. Empty: never. Called from any thread.
  std::function<bool()> stop_requested;
};

class NodeBoundSource {
 public:
  virtual ~NodeBoundSource() = default;
  // `state`: the node's end state; `unvisited`: candidate ids not yet reached (the end excluded). A search
  // that needs to know only which bounds reach `cutoff` (its best reward) may get any value below it for a
  // bound below it.
  [[nodiscard]] virtual NodeBounds evaluate(const VehicleState& state, const std::vector<int>& unvisited,
                                            double cutoff) const = 0;
};

}  // namespace pdm
