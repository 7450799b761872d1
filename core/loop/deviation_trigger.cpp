// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/deviation_trigger.h"

#include <algorithm>
#include <cmath>

namespace pdm {
namespace {

constexpr BandQuantity kQuantities[3] = {BandQuantity::Soc, BandQuantity::Motor1Temp,
                                         BandQuantity::Motor2Temp};
constexpr const char* kNames[3] = {"soc", "motor1_temp_c", "motor2_temp_c"};

}  // namespace

void DeviationTrigger::setBand(const BandedCurves& curves) {
  has_band_ = !curves.t_s.empty() && curves.quantiles.size() >= 2;
  if (!has_band_) return;
  t_s_ = curves.t_s;
  for (int q = 0; q < 3; ++q) {
    const Band& b = curves.band(kQuantities[q]);
    lo_[q] = b.quantiles[0];
    hi_[q] = b.quantiles[1];
  }
  outside_ = 0;
  inside_ = 0;
}

std::pair<double, double> DeviationTrigger::bandAt(int q, double t_s) const {
  if (!has_band_) return {0.0, 0.0};
  // Linear interpolation on the band's grid, held at both ends.
  const auto it = std::lower_bound(t_s_.begin(), t_s_.end(), t_s);
  if (it == t_s_.begin()) return {lo_[q].front(), hi_[q].front()};
  if (it == t_s_.end()) return {lo_[q].back(), hi_[q].back()};
  const auto k = static_cast<std::size_t>(it - t_s_.begin());
  const double a = (t_s - t_s_[k - 1]) / (t_s_[k] - t_s_[k - 1]);
  return {lo_[q][k - 1] + a * (lo_[q][k] - lo_[q][k - 1]), hi_[q][k - 1] + a * (hi_[q][k] - hi_[q][k - 1])};
}

std::optional<DeviationFiring> DeviationTrigger::update(const DeviationObservation& o, double last_replan_s) {
  if (!has_band_) return std::nullopt;
  const double values[3] = {o.soc, o.motor1_temp_c, o.motor2_temp_c};
  const double margins[3] = {std::max(margins_.soc_floor, margins_.sds * o.soc_sd),
                             std::max(margins_.temp_floor_c, margins_.sds * o.motor1_temp_sd_c),
                             std::max(margins_.temp_floor_c, margins_.sds * o.motor2_temp_sd_c)};
  int worst = -1;
  double worst_excess = 0.0;
  for (int q = 0; q < 3; ++q) {
    const auto [lo, hi] = bandAt(q, o.t_s);
    // Beyond the widened band, in units of the margin (> 0 outside).
    const double excess = (std::max(lo - values[q], values[q] - hi) - margins[q]) / margins[q];
    if (excess > 0.0 && excess > worst_excess) {
      worst = q;
      worst_excess = excess;
    }
  }
  if (worst < 0) {
    outside_ = 0;
    if (!armed_ && ++inside_ >= settings_.deviation_samples) armed_ = true;
    return std::nullopt;
  }
  inside_ = 0;
  ++outside_;
  if (!armed_ || outside_ < settings_.deviation_samples) return std::nullopt;
  if (o.t_s - last_replan_s < settings_.min_replan_interval_s) return std::nullopt;
  const auto [lo, hi] = bandAt(worst, o.t_s);
  armed_ = false;
  outside_ = 0;
  return DeviationFiring{o.t_s, kNames[worst], values[worst], lo, hi, margins[worst]};
}

}  // namespace pdm
