// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/battery_energy_budget.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdm {
namespace {

constexpr std::size_t kCells = 8192;

}  // namespace

BatteryEnergyBudget::BatteryEnergyBudget(const BatteryModel& battery, double q_start_c) {
  const BatteryParams& p = battery.params();
  q_lo_ = p.qMax - p.CMax;  // SoC 0: the charge event ends the flight below it
  const double q_hi = std::max({q_start_c, p.qMax, q_lo_ + 1.0});
  dq_ = (q_hi - q_lo_) / static_cast<double>(kCells);
  voltage_.resize(kCells + 1);
  for (std::size_t i = 0; i <= kCells; ++i) {
    const double q = q_lo_ + dq_ * static_cast<double>(i);
    const double cb = battery.bulkCapacitance(battery.soc(q));
    // A non-positive capacitance has no physical voltage; treat it as unbounded so nothing is pruned.
    voltage_[i] = cb > 0.0 ? q / cb : std::numeric_limits<double>::infinity();
  }
  // Within a cell the smooth V_b moves by about the difference of its ends; adding that difference on top of
  // the larger end keeps the bound above the curve even where it is not monotone.
  cell_max_.resize(kCells);
  prefix_max_.resize(kCells);
  for (std::size_t i = 0; i < kCells; ++i) {
    const double a = voltage_[i], b = voltage_[i + 1];
    cell_max_[i] = std::max(a, b) + std::abs(b - a);
    prefix_max_[i] = i == 0 ? cell_max_[i] : std::max(prefix_max_[i - 1], cell_max_[i]);
  }
  // The floor: one cell below the first cell whose upper bound reaches VEOD (never above the true floor).
  std::size_t first = kCells;
  for (std::size_t i = 0; i < kCells; ++i) {
    if (cell_max_[i] >= p.VEOD) {
      first = i;
      break;
    }
  }
  const std::size_t floor_cell = first == 0 ? 0 : first - 1;
  q_floor_ = q_lo_ + dq_ * static_cast<double>(floor_cell);
  energy_.assign(kCells + 1, 0.0);
  for (std::size_t i = floor_cell; i < kCells; ++i) energy_[i + 1] = energy_[i] + cell_max_[i] * dq_;
}

double BatteryEnergyBudget::cellAt(double q, std::size_t* index) const {
  const double x = (q - q_lo_) / dq_;
  const double i = std::clamp(std::floor(x), 0.0, static_cast<double>(kCells - 1));
  *index = static_cast<std::size_t>(i);
  return q - (q_lo_ + dq_ * i);
}

double BatteryEnergyBudget::energyAbove(double q_b_c) const {
  if (!(q_b_c > q_floor_)) return 0.0;
  if (q_b_c >= q_lo_ + dq_ * static_cast<double>(kCells)) {
    // Above the grid (never for a real state): extend with the top cell's bound.
    return energy_.back() + prefix_max_.back() * (q_b_c - (q_lo_ + dq_ * static_cast<double>(kCells)));
  }
  std::size_t i = 0;
  const double within = cellAt(q_b_c, &i);
  return energy_[i] + cell_max_[i] * std::max(0.0, within);
}

double BatteryEnergyBudget::chargeWithEnergyAbove(double energy_j) const {
  if (!(energy_j > 0.0)) return q_floor_;
  const double q_top = q_lo_ + dq_ * static_cast<double>(kCells);
  if (energy_j >= energy_.back()) return q_top + (energy_j - energy_.back()) / prefix_max_.back();
  // energy_ is 0 up to the floor's cell and increasing after it: the cell whose span holds energy_j.
  const auto it = std::upper_bound(energy_.begin(), energy_.end(), energy_j);
  const std::size_t i = static_cast<std::size_t>(it - energy_.begin()) - 1;
  const double q_i = q_lo_ + dq_ * static_cast<double>(i);
  return std::min(q_i + dq_, q_i + (energy_j - energy_[i]) / cell_max_[i]);
}

double BatteryEnergyBudget::maxVoltage(double q_b_c) const {
  std::size_t i = 0;
  (void)cellAt(q_b_c, &i);
  return prefix_max_[i];
}

}  // namespace pdm
