// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/leg_memo.h"

#include <cmath>
#include <numbers>

namespace pdm {

LegEstimate LegMemo::leg(int from_id, const Kinematics& from, int to_id) {
  if (from_id < 0 || to_id < 0 || from_id >= (1 << 20) || to_id >= (1 << 20))
    return model_->leg(from_id, from, to_id);
  constexpr double kBins = 1u << 20;
  const double turns = from.heading_rad / (2.0 * std::numbers::pi);
  const double bin = std::floor((turns - std::floor(turns)) * kBins + 0.5);
  const std::uint64_t key = (static_cast<std::uint64_t>(from_id) << 42) |
                            (static_cast<std::uint64_t>(to_id) << 21) |
                            (static_cast<std::uint64_t>(bin) & ((1u << 21) - 1));
  if (auto it = legs_.find(key); it != legs_.end()) return it->second;
  if (legs_.size() >= kMaxEntries) legs_.clear();
  Kinematics snapped = from;
  snapped.heading_rad = bin / kBins * 2.0 * std::numbers::pi;
  return legs_.emplace(key, model_->leg(from_id, snapped, to_id)).first->second;
}

}  // namespace pdm
