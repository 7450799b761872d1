// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Seeded random scenarios like the paper's (Table 1, Section 8): N waypoints in a box around home, the
// bundled edge540, the initial route 1, 2, ..., N, 1 and motor 2 failing half-way along the leg 2 -> 3 —
// or, `healthy`, no fault at all: the mission is then planned before take-off (paper Section 5, an empty
// fault set). The same options always give the same scenario (own RNG, no std distributions); the fault
// never changes the draws, so a healthy scenario has the waypoints of its faulted twin. A pure function. In
// io/ because it takes the vehicle from the bundled files (io/bundled_vehicles.h).
#include <cstdint>
#include <optional>
#include <string>

#include "mission/scenario.h"

namespace pdm {

struct GeneratorOptions {
  int waypoints = 10;  // N, home included; in [kMinWaypoints, kMaxWaypoints]
  std::uint64_t seed = 1;
  double half_extent_m = 6000.0;  // x_m, y_m uniform in [-half, half] (Table 1: within ~5 km of home)
  double z_min_m = 300.0, z_max_m = 900.0;
  double airspeed_min_mps = 25.0, airspeed_max_mps = 45.0;  // whole m/s
  double bank_min_deg = 10.0, bank_max_deg = 30.0;          // whole degrees
  double reward_min = 30.0, reward_max = 100.0;             // whole numbers
  double min_separation_m = 500.0;  // between any two waypoints (horizontal), when it can be met
  double fault_fraction = 0.5;      // of the leg 2 -> 3 (2 -> 1 when N = 2)
  bool healthy = false;             // no fault: plan the whole mission before take-off

  static constexpr int kMinWaypoints = 2;
  static constexpr int kMaxWaypoints = 200;
  // Why the options cannot be used, or nothing.
  [[nodiscard]] std::optional<std::string> problem() const;
};

// Throws std::invalid_argument with problem() for invalid options.
[[nodiscard]] Scenario generateScenario(const GeneratorOptions& options);

}  // namespace pdm
