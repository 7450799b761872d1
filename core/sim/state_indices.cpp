// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/state_indices.h"

#include <algorithm>

namespace pdm {

HealthLimits healthLimits(const VehicleModel& model) {
  const VehicleParams& p = model.params();
  const double motor_lim = p.motor_temp_limit_c + kCelsiusToKelvin;
  const double motor_nom = p.motor_nominal_temp_c + kCelsiusToKelvin;
  const double batt_lim = p.battery_temp_limit_c + kCelsiusToKelvin;
  const double batt_nom = model.battery().params().Ta;
  return {motor_lim, motor_lim - motor_nom, batt_lim, batt_lim - batt_nom};
}

bool positiveMarginMeansWithinLimits(const VehicleModel& model) {
  const HealthLimits l = healthLimits(model);
  return l.motor_span_k > 0.0 && l.battery_span_k > 0.0 && model.battery().params().VDropoff > 0.0;
}

double healthIndex(const VehicleModel& model, double motor1_k, double motor2_k, double battery_k) {
  const HealthLimits l = healthLimits(model);
  const double hottest = std::max(motor1_k, motor2_k);
  const double h_motor = (l.motor_limit_k - hottest) / l.motor_span_k;
  const double h_batt = (l.battery_limit_k - battery_k) / l.battery_span_k;
  return std::clamp(std::min(h_motor, h_batt), 0.0, 1.0);
}

}  // namespace pdm
