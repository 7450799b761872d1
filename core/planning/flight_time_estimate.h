// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A cheap stand-in for the evaluator that heuristics use to decide what is worth evaluating: the time of
// each leg from a rung's table (mission/flight_model.h, legTimeEstimates()). The simulator's table takes a
// leg's 3-D straight-line length over the airspeed commanded for the waypoint it goes to (no turns, climbs
// or heating; table()); the kinematic point's is its length. Immutable after construction, thread-safe.
#include <limits>
#include <vector>

#include "mission/leg_cost_matrix.h"
#include "mission/replanning_problem.h"

namespace pdm {

class FlightTimeEstimate {
 public:
  static constexpr int kStartId = std::numeric_limits<int>::min();  // the start state, as a 'from'

  // The simulator's table of `problem`, ending at its terminal.
  explicit FlightTimeEstimate(const ReplanningProblem& problem);
  // A rung's table; routes end at `end_id`.
  FlightTimeEstimate(LegCostMatrix times_s, int end_id) : end_(end_id), times_(std::move(times_s)) {}

  // The straight-line table of a problem (row and column 0 the start state).
  [[nodiscard]] static LegCostMatrix table(const ReplanningProblem& problem);

  // Seconds from `from` (a waypoint id or kStartId) to waypoint `to`; 0 for an unknown id.
  [[nodiscard]] double legTime(int from, int to) const {
    return times_.leg(from == kStartId ? LegCostMatrix::kStart : from, to);
  }
  // Seconds of start -> body... -> end.
  [[nodiscard]] double routeTime(const std::vector<int>& body) const;

 private:
  int end_;
  LegCostMatrix times_;
};

}  // namespace pdm
