// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/state_indices.h"

#include <algorithm>

namespace pdm {

double healthIndex(const VehicleModel& model, double motor1_k, double motor2_k, double battery_k) {
  const VehicleParams& p = model.params();
  const double motor_lim = p.motor_temp_limit_c + kCelsiusToKelvin;
  const double motor_nom = p.motor_nominal_temp_c + kCelsiusToKelvin;
  const double batt_lim = p.battery_temp_limit_c + kCelsiusToKelvin;
  const double batt_nom = model.battery().params().Ta;
  const double hottest = std::max(motor1_k, motor2_k);
  const double h_motor = (motor_lim - hottest) / (motor_lim - motor_nom);
  const double h_batt = (batt_lim - battery_k) / (batt_lim - batt_nom);
  return std::clamp(std::min(h_motor, h_batt), 0.0, 1.0);
}

}  // namespace pdm
