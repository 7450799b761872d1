// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The normalised indices of a predicted state (paper Section 4, docs/simulator.md#indices-failure-reward):
// energy index h_e from the battery and health index h_h = min over monitored components of (T_limit - T) /
// (T_limit - T_o).
#include "model/vehicle_model.h"
#include "sim/vehicle_state.h"

namespace pdm {

// The temperature limits of h_h and their spans above the nominal temperatures (kelvin), as it divides by
// them.
struct HealthLimits {
  double motor_limit_k, motor_span_k, battery_limit_k, battery_span_k;
};
[[nodiscard]] HealthLimits healthLimits(const VehicleModel& model);
// Whether a positive margin puts every limit on its safe side: the motors and the battery below their
// temperature limits, the voltage above VEOD and the SoC above 0 (every span positive).
[[nodiscard]] bool positiveMarginMeansWithinLimits(const VehicleModel& model);
// h_h of the temperatures given (kelvin).
[[nodiscard]] double healthIndex(const VehicleModel& model, double motor1_k, double motor2_k,
                                 double battery_k);
[[nodiscard]] inline double healthIndex(const VehicleModel& model, const VehicleState& s) {
  return healthIndex(model, s.motor1_temp_k, s.motor2_temp_k, s.battery.temp_k);
}
[[nodiscard]] inline double energyIndex(const VehicleModel& model, const VehicleState& s) {
  return model.battery().energyIndex(s.battery);
}
// min(h_e, h_h) at a state: the tighter of the two normalised budgets (the margin's integrand).
[[nodiscard]] inline double marginIndex(const VehicleModel& model, const VehicleState& s) {
  const double h_e = energyIndex(model, s);
  const double h_h = healthIndex(model, s);
  return h_e < h_h ? h_e : h_h;
}
// The same of a continuous state array y (kStateSize values in the layout of sim/vehicle_state.h).
[[nodiscard]] inline double marginIndex(const VehicleModel& model, const double* y) {
  const double h_e = model.battery().energyIndex({y[kQb], y[kQcp], y[kQcs], y[kBatteryTemp]});
  const double h_h = healthIndex(model, y[kMotor1Temp], y[kMotor2Temp], y[kBatteryTemp]);
  return h_e < h_h ? h_e : h_h;
}

}  // namespace pdm
