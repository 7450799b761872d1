// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/noise_offset.h"

#include "sim/vehicle_state.h"

namespace pdm {

void NoiseOffset::setPath(const DisturbancePath* path, double charge_per_soc_c) {
  path_ = path && path->hasNoise() ? path : nullptr;
  charge_per_soc_c_ = charge_per_soc_c;
  cells_.clear();
}

void NoiseOffset::extendTo(std::size_t k) {
  if (cells_.size() > k) return;
  // Cells in chunks of 32, so that the shared path is locked once per chunk, not once per cell (the cells
  // beyond the flight are pure functions of their index: reading them early changes nothing).
  constexpr std::size_t kChunk = 32;
  const std::size_t first = cells_.size();
  for (const DisturbanceCell& c : path_->cells(first, k + kChunk - first)) {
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

void NoiseOffset::apply(double t_s, double* y, double sign) {
  if (!path_ || !(t_s > path_->origin())) return;
  const std::size_t k = path_->cellIndex(t_s);
  extendTo(k);
  const double dt = t_s - path_->cellStart(k);
  const Components& z0 = cells_[k].start;
  const Components& r = cells_[k].rate;
  y[kQb] += sign * (z0[0] + r[0] * dt);
  y[kBatteryTemp] += sign * (z0[1] + r[1] * dt);
  y[kMotor1Temp] += sign * (z0[2] + r[2] * dt);
  y[kMotor2Temp] += sign * (z0[3] + r[3] * dt);
}

}  // namespace pdm
