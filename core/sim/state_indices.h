// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The normalised indices of a predicted state (paper Section 4, SIMULATOR.md section 6): energy index h_e
// from the battery and health index h_h = min over monitored components of (T_limit - T) / (T_limit - T_o).
#include "model/vehicle_model.h"
#include "sim/vehicle_state.h"

namespace pdm {

[[nodiscard]] double healthIndex(const VehicleModel& model, const VehicleState& s);
[[nodiscard]] inline double energyIndex(const VehicleModel& model, const VehicleState& s) {
  return model.battery().energyIndex(s.battery);
}

}  // namespace pdm
