// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/track_progress.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pdm {
namespace {

constexpr double kMinGroundSpeed_mps = 1.0;
// Pieces past the arrival, so that root finding may overshoot the target a little.
constexpr double kOvershoot_s = 2.0;

}  // namespace

TrackProgress::TrackProgress(double t0_s, double length_m, double track_rad, double v_h,
                             const WindVector& mean, const DisturbancePath* path)
    : track_rad_(track_rad), ux_(std::cos(track_rad)), uy_(std::sin(track_rad)) {
  const bool gusts = path && path->hasGusts();
  // One piece per cell: reserve the cells of the mean wind's ground speed (gusts may need a few more).
  const double cells = length_m / std::max(1.0, v_h - mean.speed()) / DisturbancePath::kCell_s;
  pieces_.reserve(gusts ? static_cast<std::size_t>(std::min(cells, 4096.0)) + 4 : 1);
  double t = t0_s, s = 0.0;
  // The gusts a chunk at a time (one lock of the shared path each).
  std::array<DisturbanceCell, DisturbancePath::kChunk> chunk;
  std::size_t chunk_first = 0;
  bool chunk_read = false;
  while (true) {
    WindVector w = mean;
    double cell_end = std::numeric_limits<double>::infinity();
    if (gusts) {
      const std::size_t k = path->cellIndex(t);
      if (!chunk_read || k < chunk_first || k >= chunk_first + chunk.size()) {
        chunk_first = k;
        chunk_read = true;
        path->copyCells(k, chunk.size(), chunk.data());
      }
      w = mean + chunk[k - chunk_first].gust;
      cell_end = path->cellStart(k + 1);
    }
    const CrabVector c = crabVector(ux_, uy_, v_h, w);
    if (!(c.ground_speed_mps > kMinGroundSpeed_mps)) {
      failure_s_ = t;
      pieces_.push_back({t, s, 0.0, c});
      return;
    }
    pieces_.push_back({t, s, c.ground_speed_mps, c});
    const double reach = t + (length_m - s) / c.ground_speed_mps;
    if (!std::isfinite(arrival_s_) && reach <= cell_end) arrival_s_ = reach;
    if (std::isfinite(arrival_s_) && cell_end >= arrival_s_ + kOvershoot_s) return;
    s += c.ground_speed_mps * (cell_end - t);
    t = cell_end;
  }
}

const TrackProgress::Piece& TrackProgress::pieceAt(double t_s) const {
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t_s,
                                   [](double t, const Piece& p) { return t < p.t0_s; });
  return it == pieces_.begin() ? pieces_.front() : *std::prev(it);
}

double TrackProgress::distanceAt(double t_s) const {
  const Piece& p = pieceAt(t_s);
  return p.s0_m + p.speed_mps * std::max(0.0, t_s - p.t0_s);
}

double TrackProgress::airHeadingAt(double t_s) const {
  return crabHeading(pieceAt(t_s).crab, ux_, uy_, track_rad_);
}

}  // namespace pdm
