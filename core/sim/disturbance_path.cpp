// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/disturbance_path.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pdm {

DisturbancePath::DisturbancePath(double origin_s, bool gusts, bool noise, Generator generator)
    : origin_s_(origin_s), gusts_(gusts), noise_(noise), generator_(std::move(generator)) {}

void DisturbancePath::extendTo(std::size_t k) const {
  std::array<DisturbanceCell, kChunk> chunk;
  while (cells_.size() <= k) {
    const std::size_t first = cells_.size();
    generator_(first, kChunk, first == 0 ? nullptr : &cells_[first - 1], chunk.data());
    for (const DisturbanceCell& c : chunk) cells_.push_back(c);
  }
}

DisturbanceCell DisturbancePath::cell(std::size_t k) const {
  std::lock_guard lock(mutex_);
  extendTo(k);
  return cells_[k];
}

void DisturbancePath::copyCells(std::size_t first, std::size_t count, DisturbanceCell* out) const {
  if (count == 0) return;
  std::lock_guard lock(mutex_);
  extendTo(first + count - 1);
  for (std::size_t i = 0; i < count; ++i) out[i] = cells_[first + i];
}

WindVector DisturbancePath::gustDisplacement(double t0_s, double t1_s) const {
  WindVector d;
  if (!gusts_ || !(t1_s > t0_s)) return d;
  const std::size_t first = cellIndex(t0_s), last = cellIndex(t1_s);
  std::lock_guard lock(mutex_);
  extendTo(last);
  for (std::size_t k = first; k <= last; ++k) {
    const double a = std::max(t0_s, k == first ? t0_s : cellStart(k));
    const double b = std::min(t1_s, cellStart(k + 1));
    if (!(b > a)) continue;
    d.east_mps += cells_[k].gust.east_mps * (b - a);
    d.north_mps += cells_[k].gust.north_mps * (b - a);
  }
  return d;  // metres, in the vector's fields
}

double DisturbancePath::maxGust(std::size_t cells) const {
  if (!gusts_ || cells == 0) return 0.0;
  std::lock_guard lock(mutex_);
  extendTo(cells - 1);
  if (cells < max_gust_cells_) {  // a shorter horizon than asked before: its own scan
    double m = 0.0;
    for (std::size_t k = 0; k < cells; ++k) m = std::max(m, cells_[k].gust.speed());
    return m;
  }
  for (std::size_t k = max_gust_cells_; k < cells; ++k)
    max_gust_ = std::max(max_gust_, cells_[k].gust.speed());
  max_gust_cells_ = cells;
  return max_gust_;
}

}  // namespace pdm
