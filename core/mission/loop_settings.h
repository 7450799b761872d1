// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The mission loop's settings (docs/mission_loop.md, docs/formats.md#uncertainty-wind-and-the-mission-loop-scenario-keys): the telemetry the vehicle sends
// (`sensors`: rate and Gaussian noise of each measurement) and the decision maker's triggers (`dm`).
// Defaults resemble a small autopilot's sensors (docs/mission_loop.md). `truth` fixes hidden values of
// every flight of the scenario instead of drawing them (what the vehicle really is; DX and DM never read
// it). Plain data.
#include <optional>
#include <array>

namespace pdm {

struct SensorSettings {
  double rate_hz = 1.0;
  double voltage_sigma_v = 0.05;
  double current_sigma_a = 0.2;
  double temp_sigma_c = 0.5;
  double position_sigma_m = 2.0;
  double airspeed_sigma_mps = 0.5;  // a pitot-static airspeed
  bool operator==(const SensorSettings&) const = default;
};

struct DmSettings {
  double latency_s = 2.0;                        // mission time the planner takes (a flight stays reproducible)
  std::array<double, 2> deviation_band{0.01, 0.99};  // the stored predicted band, as quantiles
  int deviation_samples = 5;                     // consecutive telemetry samples outside the band
  double min_replan_interval_s = 30.0;
  bool operator==(const DmSettings&) const = default;
};

// The `truth` block: each value given replaces the draw of that source from the `uncertainty` block in the
// truth of every flight (relative to the vehicle's nominal value: -0.15 = 15 % less).
struct TruthSettings {
  std::optional<double> capacity_rel;
  std::optional<double> resistance_rel;
  std::optional<double> heat_transfer_rel;
  bool operator==(const TruthSettings&) const = default;
};

}  // namespace pdm
