// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A discharge of the Daigle et al. battery (docs/simulator.md#battery-and-temperatures) under a measured current profile,
// sampled at the measured times: what the battery fit compares with the measured voltage, and what
// `pdm battery --profile` replays. The current is interpolated linearly between the given times (held at
// its first value before the first), so the right-hand side stays continuous and CVODE needs no restarts.
// No end-of-discharge stop: the model runs through the whole profile; a cell that runs out of charge on the
// way (q_b <= 0, or a fitted cubic C_b no longer positive; or CVODE giving up there) reads 0 V from that
// row on, so that a fit is pushed away from a cell too small for its data. A pure function, thread-safe.
#include <optional>
#include <string>
#include <vector>

#include "model/battery_params.h"

namespace pdm {

struct ProfileDischargeOptions {
  double rtol = 1e-8;        // CVODE relative tolerance (absolute ones from the parameters' scales)
  double max_step_s = 10.0;  // s, CVODE's largest internal step
  double initial_soc = 1.0;  // the start at t = 0, both RC branches at rest, in (0, 1]
};

struct ProfileDischargeResult {
  bool ok = false;  // false: the inputs were invalid (error says why)
  std::string error;
  std::optional<std::size_t> exhausted_from;  // the first row of a cell out of charge (0 V from there)
  std::vector<double> voltage_v;  // V, terminal voltage at each time
  std::vector<double> soc;        // eq 19
  long steps = 0;                 // CVODE steps taken
};

// `t_s` strictly increasing from >= 0, `current_a` one per time (> 0 discharging).
[[nodiscard]] ProfileDischargeResult simulateProfileDischarge(const BatteryParams& params,
                                                              const std::vector<double>& t_s,
                                                              const std::vector<double>& current_a,
                                                              const ProfileDischargeOptions& options = {});

}  // namespace pdm
