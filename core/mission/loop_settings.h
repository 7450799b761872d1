// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The mission loop's settings (MISSION_LOOP.md, FORMATS.md section 4): the telemetry the vehicle sends
// (`sensors`: rate and Gaussian noise of each measurement) and the decision maker's triggers (`dm`).
// Defaults resemble a small autopilot's sensors (docs/mission_loop.md). Plain data.
#include <array>

namespace pdm {

struct SensorSettings {
  double rate_hz = 1.0;
  double voltage_sigma_v = 0.05;
  double current_sigma_a = 0.2;
  double temp_sigma_c = 0.5;
  double position_sigma_m = 2.0;
  bool operator==(const SensorSettings&) const = default;
};

struct DmSettings {
  double latency_s = 2.0;                        // mission time the planner takes (a flight stays reproducible)
  std::array<double, 2> deviation_band{0.01, 0.99};  // the stored predicted band, as quantiles
  int deviation_samples = 5;                     // consecutive telemetry samples outside the band
  double min_replan_interval_s = 30.0;
  bool operator==(const DmSettings&) const = default;
};

}  // namespace pdm
