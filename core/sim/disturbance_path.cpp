// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/disturbance_path.h"

#include <algorithm>
#include <cmath>

namespace pdm {

DisturbancePath::DisturbancePath(double origin_s, bool gusts, bool noise, Generator generator)
    : origin_s_(origin_s), gusts_(gusts), noise_(noise), generator_(std::move(generator)) {}

std::size_t DisturbancePath::cellIndex(double t_s) const {
  if (!(t_s > origin_s_)) return 0;
  // A time on a boundary belongs to the cell it starts (the 1e-9 absorbs rounding of origin + k).
  return static_cast<std::size_t>(std::floor((t_s - origin_s_) / kCell_s + 1e-9));
}

void DisturbancePath::extendTo(std::size_t k) const {
  while (cells_.size() <= k) {
    const std::size_t i = cells_.size();
    cells_.push_back(generator_(i, i == 0 ? nullptr : &cells_[i - 1]));
  }
}

DisturbanceCell DisturbancePath::cell(std::size_t k) const {
  std::lock_guard lock(mutex_);
  extendTo(k);
  return cells_[k];
}

std::vector<DisturbanceCell> DisturbancePath::cells(std::size_t first, std::size_t count) const {
  std::lock_guard lock(mutex_);
  if (count > 0) extendTo(first + count - 1);
  return {cells_.begin() + static_cast<std::ptrdiff_t>(first),
          cells_.begin() + static_cast<std::ptrdiff_t>(first + count)};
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
  double m = 0.0;
  for (std::size_t k = 0; k < cells; ++k) m = std::max(m, cells_[k].gust.speed());
  return m;
}

}  // namespace pdm
