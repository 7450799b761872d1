// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One number per leg between the waypoints of a problem (by id) and from its start state: a rung's static
// leg costs (planning/leg_energy_matrix.h's lower bounds on a leg's energy, the kinematic point's lengths, a
// flight-time estimate), what heuristics rank many moves with before pricing the few best. Immutable after
// construction, thread-safe.
#include <cstddef>
#include <unordered_map>
#include <vector>

namespace pdm {

class LegCostMatrix {
 public:
  static constexpr int kStart = -1;  // the start state, as a `from`

  LegCostMatrix() = default;
  // `ids`: the waypoints (ids >= 0); `values`: (n + 1) x (n + 1) row-major, row and column 0 the start state,
  // row and column i + 1 the waypoint ids[i].
  LegCostMatrix(const std::vector<int>& ids, std::vector<double> values);

  // From waypoint `from` (an id, or kStart) to waypoint `to`; 0 for unknown ids.
  [[nodiscard]] double leg(int from, int to) const {
    const std::size_t a = slot(from), b = slot(to);
    return a < rows_ && b < rows_ ? values_[a * rows_ + b] : 0.0;
  }
  [[nodiscard]] std::size_t rows() const { return rows_; }

 private:
  [[nodiscard]] std::size_t slot(int id) const {  // row 0: the start; ids map through a dense table
    if (id == kStart) return 0;
    if (id >= 0 && static_cast<std::size_t>(id) < slot_.size()) return slot_[static_cast<std::size_t>(id)];
    if (sparse_.empty()) return rows_;
    const auto it = sparse_.find(id);
    return it == sparse_.end() ? rows_ : it->second;
  }

  std::size_t rows_ = 0;
  std::vector<std::size_t> slot_;                // by id, when the ids are small
  std::unordered_map<int, std::size_t> sparse_;  // otherwise (ids up to INT_MAX are allowed)
  std::vector<double> values_;                   // rows x rows
};

}  // namespace pdm
