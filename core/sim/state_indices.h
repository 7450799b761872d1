// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The normalised indices of a predicted state (paper Section 4, docs/simulator.md#indices-failure-reward): energy index h_e
// from the battery and health index h_h = min over monitored components of (T_limit - T) / (T_limit - T_o).
#include "model/vehicle_model.h"
#include "sim/vehicle_state.h"

namespace pdm {

[[nodiscard]] double healthIndex(const VehicleModel& model, const VehicleState& s);
[[nodiscard]] inline double energyIndex(const VehicleModel& model, const VehicleState& s) {
  return model.battery().energyIndex(s.battery);
}
// min(h_e, h_h) at a state: the tighter of the two normalised budgets (the margin's integrand).
[[nodiscard]] inline double marginIndex(const VehicleModel& model, const VehicleState& s) {
  const double h_e = energyIndex(model, s);
  const double h_h = healthIndex(model, s);
  return h_e < h_h ? h_e : h_h;
}

}  // namespace pdm
