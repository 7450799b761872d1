// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/particle_propagator.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pdm {
namespace {

using State = std::array<double, 6>;  // q_b, q_cp, q_cs, battery, motor 1, motor 2 temperature (K)

// The simulator's right-hand side (sim/flight_dynamics.cpp) at electrical power `power_w`.
State derivative(const VehicleModel& model, const State& y, double power_w, const DriveConfig& drive,
                 double transfer_w_per_k) {
  const BatteryModel& battery = model.battery();
  const BatteryState bs{y[0], y[1], y[2], y[3]};
  const double voltage = std::max(battery.terminalVoltage(bs), 1e-3);
  const double current = power_w / voltage;
  BatteryState d;
  battery.derivatives(bs, current, d);
  const MotorThermal& thermal = model.motorThermal();
  return {d.q_b,
          d.q_cp,
          d.q_cs,
          d.temp_k,
          thermal.derivativeWith(transfer_w_per_k, y[4], drive.motor1_share * current),
          thermal.derivativeWith(transfer_w_per_k, y[5], drive.motor2_share * current)};
}

State axpy(const State& y, double h, const State& k) {
  State r;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = y[i] + h * k[i];
  return r;
}

}  // namespace

double ParticlePropagator::electricalPowerW(const VehicleModel& model, const TelemetrySample& z,
                                            const DriveConfig& drive) {
  return model.propulsion().demand(z.commanded_thrust_n, z.commanded_airspeed_mps, drive).electrical_power_w;
}

void ParticlePropagator::propagate(BeliefParticle& p, const TelemetrySample& from, const TelemetrySample& to,
                                   int failed_motor) const {
  const double span = to.t_s - from.t_s;
  if (!(span > 0.0)) return;
  const VehicleModel& model = *p.model;
  const DriveConfig drive = p.drive(failed_motor);
  const double p0 = electricalPowerW(model, from, drive);
  const double p1 = electricalPowerW(model, to, drive);
  const double transfer = model.motorThermal().transferAt(from.commanded_airspeed_mps);
  auto power = [&](double s) { return p0 + (p1 - p0) * s / span; };
  State y{p.battery.q_b, p.battery.q_cp, p.battery.q_cs, p.battery.temp_k, p.motor1_temp_k, p.motor2_temp_k};
  const int steps = std::max(1, static_cast<int>(std::ceil(span / max_step_s_ - 1e-9)));
  const double h = span / steps;
  for (int i = 0; i < steps; ++i) {
    const double s = i * h;
    const State k1 = derivative(model, y, power(s), drive, transfer);
    const State k2 = derivative(model, axpy(y, 0.5 * h, k1), power(s + 0.5 * h), drive, transfer);
    const State k3 = derivative(model, axpy(y, 0.5 * h, k2), power(s + 0.5 * h), drive, transfer);
    const State k4 = derivative(model, axpy(y, h, k3), power(s + h), drive, transfer);
    for (std::size_t j = 0; j < y.size(); ++j) y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
  }
  p.battery = {y[0], y[1], y[2], y[3]};
  p.motor1_temp_k = y[4];
  p.motor2_temp_k = y[5];
  if (failed_motor != 0 && p.growth_per_s > 0.0)
    p.magnitude = std::min(1.0, p.magnitude + p.growth_per_s * span);
}

PredictedMeasurement ParticlePropagator::predict(const BeliefParticle& p, const TelemetrySample& z,
                                                 int failed_motor) {
  const DriveConfig drive = p.drive(failed_motor);
  PredictedMeasurement m;
  m.voltage_v = p.model->battery().terminalVoltage(p.battery);
  m.current_a = electricalPowerW(*p.model, z, drive) / std::max(m.voltage_v, 1e-3);
  m.motor1_current_a = drive.motor1_share * m.current_a;
  m.motor2_current_a = drive.motor2_share * m.current_a;
  m.battery_temp_c = p.battery.temp_k - kCelsiusToKelvin;
  m.motor1_temp_c = p.motor1_temp_k - kCelsiusToKelvin;
  m.motor2_temp_c = p.motor2_temp_k - kCelsiusToKelvin;
  return m;
}

}  // namespace pdm
