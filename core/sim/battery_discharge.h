// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Constant-current discharge of the Daigle et al. battery (docs/simulator.md#battery-and-temperatures) down to end of discharge:
// the state (q_b, q_cp, q_cs, T_b) is integrated by CVODE with the sample period as largest step, and the
// crossing V = VEOD is located by root finding. A pure function of its inputs, safe to call from any thread
// (each call owns its integrator). SI units: s, V, A; SoC is a fraction (eq 19).
#include <string>
#include <vector>

#include "model/battery_params.h"

namespace pdm {

struct DischargeOptions {
  double current_a = 0.0;   // A, constant discharge current (> 0 discharging)
  double dt_s = 1.0;        // s, sample period; also CVODE's largest internal step
  double rtol = 1e-8;       // CVODE relative tolerance; absolute ones follow from the parameters' scales
  double max_time_s = 1e6;  // s, the discharge stops here when end of discharge has not come first
  double initial_soc = 1.0; // the start, with both RC branches at rest (q_cp = q_cs = 0), in (0, 1]

  // True when every field is finite and positive; otherwise false, and `error` (if given) names the field.
  [[nodiscard]] bool validate(std::string* error = nullptr) const;
};

struct DischargeSample {
  double t_s = 0.0;
  double voltage_v = 0.0;  // terminal voltage V = V_b - V_cp - V_cs
  double soc = 0.0;        // eq 19
};

struct DischargeResult {
  // One sample every dt_s from t = 0 and, when reached_eod, a last one exactly at end of discharge.
  std::vector<DischargeSample> samples;
  bool reached_eod = false;
  double eod_time_s = 0.0;  // s, valid when reached_eod
};

// Throws std::invalid_argument for invalid options and std::runtime_error when CVODE fails.
[[nodiscard]] DischargeResult simulateConstantCurrentDischarge(const BatteryParams& params,
                                                               const DischargeOptions& options);

}  // namespace pdm
