// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A cheap stand-in for the simulator that heuristics use to decide what is worth simulating: a leg takes
// its 3-D straight-line length over the airspeed commanded for the waypoint it goes to (no turns, climbs or
// heating). Tabulated once per problem; immutable afterwards, so thread-safe to read.
#include <limits>
#include <unordered_map>
#include <vector>

#include "mission/replanning_problem.h"

namespace pdm {

class FlightTimeEstimate {
 public:
  static constexpr int kStartId = std::numeric_limits<int>::min();  // the start state, as a 'from'

  explicit FlightTimeEstimate(const ReplanningProblem& problem);

  // Seconds from `from` (a waypoint id or kStartId) to waypoint `to`; 0 for an unknown id.
  [[nodiscard]] double legTime(int from, int to) const;
  // Seconds of start -> body... -> home.
  [[nodiscard]] double routeTime(const std::vector<int>& body) const;

 private:
  [[nodiscard]] std::size_t slot(int id) const;

  int home_;
  std::unordered_map<int, std::size_t> slot_;  // id -> row; row 0 is the start state
  std::vector<double> time_s_;                 // rows x rows
  std::size_t rows_ = 0;
};

}  // namespace pdm
