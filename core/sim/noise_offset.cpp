// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/noise_offset.h"

namespace pdm {

void NoiseOffset::setPath(const DisturbancePath* path, double charge_per_soc_c) {
  path_ = path && path->hasNoise() ? path : nullptr;
  charge_per_soc_c_ = charge_per_soc_c;
  cells_.clear();
  last_t_s_ = std::numeric_limits<double>::quiet_NaN();
}

void NoiseOffset::extendTo(std::size_t k) {
  if (cells_.size() > k) return;
  std::array<DisturbanceCell, DisturbancePath::kChunk> chunk;  // one lock of the shared path per chunk
  while (cells_.size() <= k) {
    path_->copyCells(cells_.size(), chunk.size(), chunk.data());
    for (const DisturbanceCell& c : chunk) {
      const std::size_t i = cells_.size();
      Cell next;
      next.rate = {c.soc_rate_per_s * charge_per_soc_c_, c.battery_temp_rate_kps, c.motor1_temp_rate_kps,
                   c.motor2_temp_rate_kps};
      next.start = {};
      if (i > 0)
        for (std::size_t j = 0; j < next.start.size(); ++j)
          next.start[j] = cells_[i - 1].start[j] + cells_[i - 1].rate[j] * DisturbancePath::kCell_s;
      cells_.push_back(next);
    }
  }
}

void NoiseOffset::refresh(double t_s) {
  const std::size_t k = path_->cellIndex(t_s);
  extendTo(k);
  const double dt = t_s - path_->cellStart(k);
  const Components& z0 = cells_[k].start;
  const Components& r = cells_[k].rate;
  for (std::size_t j = 0; j < last_z_.size(); ++j) last_z_[j] = z0[j] + r[j] * dt;
  last_t_s_ = t_s;
}

}  // namespace pdm
