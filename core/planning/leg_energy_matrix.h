// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The heading-free lower bound of planning/leg_cost_bound.h on every leg's energy, tabulated by waypoint id
// once per problem (and from the start state): what heuristics rank many insertions with before pricing the
// few best with the kinematic model. Immutable after construction, thread-safe.
#include <vector>

#include "mission/replanning_problem.h"

namespace pdm {

class LegEnergyMatrix {
 public:
  explicit LegEnergyMatrix(const ReplanningProblem& problem);

  // Joules from waypoint `from` (an id, or kStart for the start state) to waypoint `to`; 0 for unknown ids.
  [[nodiscard]] double leg(int from, int to) const {
    const std::size_t a = slot(from), b = slot(to);
    return a < rows_ && b < rows_ ? joules_[a * rows_ + b] : 0.0;
  }
  static constexpr int kStart = -1;

 private:
  [[nodiscard]] std::size_t slot(int id) const {  // row 0: the start; ids map through a dense table
    if (id == kStart) return 0;
    return id >= 0 && static_cast<std::size_t>(id) < slot_.size() ? slot_[static_cast<std::size_t>(id)]
                                                                  : rows_;
  }

  std::size_t rows_ = 0;
  std::vector<std::size_t> slot_;  // by id
  std::vector<double> joules_;     // rows x rows
};

}  // namespace pdm
