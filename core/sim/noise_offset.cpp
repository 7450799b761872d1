// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/noise_offset.h"

#include "sim/vehicle_state.h"

namespace pdm {

void NoiseOffset::setPath(const DisturbancePath* path, double charge_per_soc_c) {
  path_ = path && path->hasNoise() ? path : nullptr;
  charge_per_soc_c_ = charge_per_soc_c;
  start_.clear();
  rate_.clear();
}

void NoiseOffset::extendTo(std::size_t k) {
  while (rate_.size() <= k) {
    const std::size_t i = rate_.size();
    const DisturbanceCell c = path_->cell(i);
    rate_.push_back({c.soc_rate_per_s * charge_per_soc_c_, c.battery_temp_rate_kps, c.motor1_temp_rate_kps,
                     c.motor2_temp_rate_kps});
    Components z{};
    if (i > 0)
      for (std::size_t j = 0; j < z.size(); ++j)
        z[j] = start_[i - 1][j] + rate_[i - 1][j] * DisturbancePath::kCell_s;
    start_.push_back(z);
  }
}

void NoiseOffset::apply(double t_s, double* y, double sign) {
  if (!path_ || !(t_s > path_->origin())) return;
  const std::size_t k = path_->cellIndex(t_s);
  extendTo(k);
  const double dt = t_s - path_->cellStart(k);
  const Components& z0 = start_[k];
  const Components& r = rate_[k];
  y[kQb] += sign * (z0[0] + r[0] * dt);
  y[kBatteryTemp] += sign * (z0[1] + r[1] * dt);
  y[kMotor1Temp] += sign * (z0[2] + r[2] * dt);
  y[kMotor2Temp] += sign * (z0[3] + r[3] * dt);
}

}  // namespace pdm
