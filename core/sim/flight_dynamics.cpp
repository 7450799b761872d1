// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/flight_dynamics.h"

#include <algorithm>
#include <cmath>

#include "model/atmosphere.h"
#include "sim/segment_power.h"

namespace pdm {

FlightDynamics::FlightDynamics(const VehicleModel& model)
    : model_(model),
      motor_limit_k_(model.params().motor_temp_limit_c + kCelsiusToKelvin),
      battery_limit_k_(model.params().battery_temp_limit_c + kCelsiusToKelvin) {}

void FlightDynamics::setSegment(const FlightSegment& segment, const DriveConfig& drive,
                                double segment_start_s) {
  segment_ = segment;
  drive_ = drive;
  segment_start_s_ = segment_start_s;
  refreshPower();
}

void FlightDynamics::setDrive(const DriveConfig& drive) {
  drive_ = drive;
  refreshPower();
}

void FlightDynamics::setTarget(bool active, double length_m, const TrackProgress* track) {
  target_active_ = active;
  target_length_m_ = length_m;
  track_ = track;
}

double FlightDynamics::thrustAt(double airspeed_mps) const {
  return segmentThrust(model_, segment_, airspeed_mps);
}

void FlightDynamics::refreshPower() {
  constant_power_w_ = segmentPower(model_, segment_, segment_.start_speed_mps, drive_);
  // h(v) is a pow() when forced convection is on: once per segment, not per right-hand side.
  constant_transfer_w_per_k_ = model_.motorThermal().transferAt(segment_.start_speed_mps);
  accel_time_s_ = std::numeric_limits<double>::quiet_NaN();
}

const double* FlightDynamics::shifted(double t, const double* u, double* buffer) const {
  if (!offset_ || !offset_->active()) return u;
  for (int i = 0; i < kStateSize; ++i) buffer[i] = u[i];
  offset_->apply(t, buffer, +1.0);
  return buffer;
}

void FlightDynamics::derivatives(double t, const double* u, double* ydot) {
  double buffer[kStateSize];
  const double* y = shifted(t, u, buffer);
  const bool accelerating = segment_.kind == SegmentKind::Accelerate;
  if (accelerating && t != accel_time_s_) {
    const double airspeed = airspeedAt(t);
    accel_power_w_ = segmentPower(model_, segment_, airspeed, drive_);
    accel_transfer_w_per_k_ = model_.motorThermal().transferAt(airspeed);
    accel_time_s_ = t;
  }
  const double power_w = accelerating ? accel_power_w_ : constant_power_w_;
  const BatteryModel& battery = model_.battery();
  const BatteryState bs{y[kQb], y[kQcp], y[kQcs], y[kBatteryTemp]};
  // The voltage collapses near end of discharge; the event stops the flight before it reaches zero.
  const double voltage = std::max(battery.terminalVoltage(bs), 1e-3);
  const double current = power_w / voltage;
  BatteryState d;
  battery.derivatives(bs, current, d);
  ydot[kQb] = d.q_b;
  ydot[kQcp] = d.q_cp;
  ydot[kQcs] = d.q_cs;
  ydot[kBatteryTemp] = d.temp_k;
  const MotorThermal& thermal = model_.motorThermal();
  const double h = accelerating ? accel_transfer_w_per_k_ : constant_transfer_w_per_k_;
  ydot[kMotor1Temp] = thermal.derivativeWith(h, y[kMotor1Temp], drive_.motor1_share * current);
  ydot[kMotor2Temp] = thermal.derivativeWith(h, y[kMotor2Temp], drive_.motor2_share * current);
  if (!has_noise_) return;
  // Process noise of a sample: a random walk on SoC is one on the bulk charge.
  ydot[kQb] += noise_.soc_rate_per_s * battery.params().CMax;
  ydot[kBatteryTemp] += noise_.battery_temp_rate_kps;
  ydot[kMotor1Temp] += noise_.motor1_temp_rate_kps;
  ydot[kMotor2Temp] += noise_.motor2_temp_rate_kps;
}

void FlightDynamics::roots(double t, const double* u, double* g) {
  double buffer[kStateSize];
  const double* y = shifted(t, u, buffer);
  const BatteryModel& battery = model_.battery();
  const BatteryState bs{y[kQb], y[kQcp], y[kQcs], y[kBatteryTemp]};
  g[kRootMotor1] = motor_limit_k_ - y[kMotor1Temp];
  g[kRootMotor2] = motor_limit_k_ - y[kMotor2Temp];
  g[kRootVoltage] = battery.terminalVoltage(bs) - battery.params().VEOD;
  g[kRootCharge] = battery.soc(y[kQb]);
  g[kRootBatteryTemp] = battery_limit_k_ - y[kBatteryTemp];
  // Constant speed on the last straight: the distance flown grows linearly with time.
  if (!target_active_) {
    g[kRootTarget] = 1.0;
  } else if (track_) {
    g[kRootTarget] = target_length_m_ - track_->distanceAt(t);
  } else {
    g[kRootTarget] = target_length_m_ - segment_.start_speed_mps * (t - segment_start_s_);
  }
}

FlightOutputs FlightDynamics::outputs(double t_s, const double* y) const {
  FlightOutputs o;
  const double v = airspeedAt(t_s);
  const FlightCondition fc{v, segment_.gamma_rad, segment_.bank_rad, 0.0};
  const AeroForces f = model_.aero().forces(fc, segment_.density_kgpm3, segment_.kinematic_viscosity_m2ps);
  o.lift_n = f.lift_n;
  o.drag_n = f.drag_n;
  o.thrust_n = thrustAt(v);
  o.electrical_power_w = model_.propulsion().demand(o.thrust_n, v, drive_).electrical_power_w;
  const BatteryState bs{y[kQb], y[kQcp], y[kQcs], y[kBatteryTemp]};
  o.voltage_v = model_.battery().terminalVoltage(bs);
  o.soc = model_.battery().soc(y[kQb]);
  o.current_a = o.electrical_power_w / std::max(o.voltage_v, 1e-3);
  return o;
}

}  // namespace pdm
