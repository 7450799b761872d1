// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/vehicle_model.h"

#include <cmath>

#include "model/atmosphere.h"

namespace pdm {
namespace {

BatteryParams missionPack(const VehicleParams& v) {
  BatteryParams p = v.packParams();
  // The pack's thermal model sees the mission ambient, not the cell test's.
  p.Ta = v.ambient_temp_c + kCelsiusToKelvin;
  return p;
}

}  // namespace

VehicleModel::VehicleModel(VehicleParams params, double home_alt_amsl_m, double heat_transfer_scale)
    : params_(std::move(params)), aero_(params_), propulsion_(params_), battery_(missionPack(params_)) {
  const BatteryState half = battery_.initialState(0.5);
  nominal_voltage_v_ = battery_.terminalVoltage(half);

  FlightCondition cruise;
  cruise.airspeed_mps = params_.cruise_speed_mps;
  cruise.altitude_amsl_m = home_alt_amsl_m;
  const PowerDemand d =
      propulsion_.demand(thrustRequired(cruise, 0.0), cruise.airspeed_mps, DriveConfig::healthy(params_));
  cruise_motor_current_a_ = 0.5 * d.electrical_power_w / nominal_voltage_v_;

  thermal_.resistance_ohm = params_.motor_resistance_ohm;
  thermal_.thermal_inertia_j_per_k = params_.motor_thermal_inertia_j_per_k;
  thermal_.ambient_k = params_.ambient_temp_c + kCelsiusToKelvin;
  thermal_.reference_speed_mps = params_.cruise_speed_mps;
  thermal_.speed_exponent = params_.motor_cooling_speed_exponent;
  thermal_.transfer_w_per_k = MotorThermal::transferCoefficient(
      params_.motor_resistance_ohm, cruise_motor_current_a_, params_.motor_nominal_temp_c + kCelsiusToKelvin,
      params_.standard_ambient_c + kCelsiusToKelvin);
  if (heat_transfer_scale != 1.0) thermal_.transfer_w_per_k *= heat_transfer_scale;
}

double VehicleModel::thrustRequired(const FlightCondition& fc, double accel_mps2) const {
  const AeroForces f = aero_.forces(fc);
  return f.drag_n + params_.mass_kg * (kGravity_mps2 * std::sin(fc.gamma_rad) + accel_mps2);
}

}  // namespace pdm
