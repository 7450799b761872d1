// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One telemetry message of the vehicle (docs/mission_loop.md#what-is-simulated), at sensors.rate_hz: position, airspeed,
// battery voltage and current, each motor's current and temperature and the battery temperature, each with
// its Gaussian sensor noise; and the autopilot's guidance state, noise-free because it is what the
// autopilot commands, not a measurement (as MAVLink's NAV_CONTROLLER_OUTPUT and VFR_HUD report it): the
// heading it holds, its commanded airspeed and the thrust its commanded flight condition (airspeed,
// flight-path angle, bank, acceleration) needs through the airframe model, which carries no uncertainty in
// this project. Plain data; SI units, temperatures in Celsius as named.

namespace pdm {

struct TelemetrySample {
  long index = 0;  // k: the sample at t_s = k / rate_hz
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double airspeed_mps = 0.0;
  double voltage_v = 0.0;
  double current_a = 0.0;  // pack
  double motor1_current_a = 0.0;
  double motor2_current_a = 0.0;
  double battery_temp_c = 0.0;
  double motor1_temp_c = 0.0;
  double motor2_temp_c = 0.0;
  // Guidance (noise-free).
  double heading_deg = 0.0;  // navigation convention: from north, clockwise
  double commanded_airspeed_mps = 0.0;
  double commanded_thrust_n = 0.0;
};

}  // namespace pdm
