// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The legs a heuristic asks a rung's fast model (mission/flight_model.h, LegEstimator) for, remembered. A
// leg that starts at a waypoint depends only on the two waypoints and the heading it starts with, which is
// rounded to a grid of 2^20 headings per turn (a third of a thousandth of a degree: a fraction of a metre
// of path) so that the same leg met again is found. Borrows the model; owned by one thread.
#include <cstdint>
#include <unordered_map>

#include "mission/flight_model.h"

namespace pdm {

class LegMemo {
 public:
  explicit LegMemo(const LegEstimator& model) : model_(&model) {}
  [[nodiscard]] const LegEstimator& model() const { return *model_; }
  // The leg from waypoint `from_id` (reached in state `from`), or from the start (`from_id` < 0), to `to_id`.
  LegEstimate leg(int from_id, const Kinematics& from, int to_id);

 private:
  static constexpr std::size_t kMaxEntries = 1u << 20;  // then it starts afresh
  const LegEstimator* model_;
  std::unordered_map<std::uint64_t, LegEstimate> legs_;
};

}  // namespace pdm
