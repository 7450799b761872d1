// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The assembled physics of one vehicle: aerodynamics, propulsion, battery pack and motor thermal model,
// with the quantities derived once at construction (pack parameters, cruise current, h of eq 22).
// Owns a copy of the parameters; immutable afterwards, so one model is shared by every simulator thread.
#include "model/aerodynamics.h"
#include "model/battery_model.h"
#include "model/motor_thermal.h"
#include "model/propulsion.h"
#include "model/vehicle_params.h"

namespace pdm {

inline constexpr double kCelsiusToKelvin = 273.15;

class VehicleModel {
 public:
  // `home_alt_amsl_m` sets the density of the cruise condition that calibrates the cooling (eq 22);
  // `heat_transfer_scale` multiplies the h that calibration gives (an uncertainty sample's motor cooling).
  explicit VehicleModel(VehicleParams params, double home_alt_amsl_m = 0.0, double heat_transfer_scale = 1.0);
  VehicleModel(const VehicleModel&) = delete;   // the sub-models point at params_
  VehicleModel& operator=(const VehicleModel&) = delete;

  [[nodiscard]] const VehicleParams& params() const { return params_; }
  [[nodiscard]] const Aerodynamics& aero() const { return aero_; }
  [[nodiscard]] const Propulsion& propulsion() const { return propulsion_; }
  [[nodiscard]] const BatteryModel& battery() const { return battery_; }
  [[nodiscard]] const MotorThermal& motorThermal() const { return thermal_; }

  // Healthy motor current in straight level cruise at v_c at the pack's nominal voltage (I_c of eq 22).
  [[nodiscard]] double cruiseMotorCurrent() const { return cruise_motor_current_a_; }
  // Pack voltage used for I_c: the rest voltage at half charge.
  [[nodiscard]] double nominalPackVoltage() const { return nominal_voltage_v_; }
  // Thrust for balanced flight at a condition with acceleration along the path.
  [[nodiscard]] double thrustRequired(const FlightCondition& fc, double accel_mps2) const;

 private:
  VehicleParams params_;
  Aerodynamics aero_;
  Propulsion propulsion_;
  BatteryModel battery_;
  MotorThermal thermal_;
  double nominal_voltage_v_ = 0.0;
  double cruise_motor_current_a_ = 0.0;
};

}  // namespace pdm
