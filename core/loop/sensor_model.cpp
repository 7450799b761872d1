// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/sensor_model.h"

#include "uncertainty/sample_streams.h"

namespace pdm {

SensorModel::SensorModel(const SensorSettings& settings, std::uint64_t seed)
    : settings_(settings), seed_(seed) {}

TelemetrySample SensorModel::measure(const TruthSample& truth) const {
  // One generator per sample, its draws in a fixed channel order.
  SeededRandom rng = cellRandom(seed_, SampleStream::Sensors, 0, 0, static_cast<std::uint64_t>(truth.index));
  auto noisy = [&](double value, double sigma) { return value + sigma * rng.normal(); };
  const TrajectorySample& s = truth.state;
  const SensorSettings& c = settings_;
  TelemetrySample z;
  z.index = truth.index;
  z.t_s = s.t_s;
  z.x_m = noisy(s.x_m, c.position_sigma_m);
  z.y_m = noisy(s.y_m, c.position_sigma_m);
  z.z_m = noisy(s.z_m, c.position_sigma_m);
  z.airspeed_mps = noisy(s.airspeed_mps, c.airspeed_sigma_mps);
  z.voltage_v = noisy(s.voltage_v, c.voltage_sigma_v);
  z.current_a = noisy(s.current_a, c.current_sigma_a);
  z.motor1_current_a = noisy(truth.motor1CurrentA(), c.current_sigma_a);
  z.motor2_current_a = noisy(truth.motor2CurrentA(), c.current_sigma_a);
  z.battery_temp_c = noisy(s.battery_temp_c, c.temp_sigma_c);
  z.motor1_temp_c = noisy(s.motor1_temp_c, c.temp_sigma_c);
  z.motor2_temp_c = noisy(s.motor2_temp_c, c.temp_sigma_c);
  z.heading_deg = s.heading_deg;
  z.commanded_airspeed_mps = s.airspeed_mps;
  z.commanded_thrust_n = s.thrust_n;
  return z;
}

}  // namespace pdm
