// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The scenario's `uncertainty` block (docs/uncertainty.md section 1, docs/formats.md#uncertainty-wind-and-the-mission-loop-scenario-keys): the standard deviation
// of every uncertain quantity, by the paper's three sources (state estimation, action effects, future
// operating conditions) plus process noise, and the sample count and allowed risk of risk-aware planning.
// Every sigma defaults to 0 (that source is certain). Plain data; io/scenario_reader checks the ranges.
#include <optional>

namespace pdm {

struct UncertaintySettings {
  int samples = 200;   // K, planning samples (and predict's default N)
  double risk = 0.05;  // the allowed probability of failure, in (0, 1)

  struct InitialState {  // the belief at the replanning moment
    double soc_sigma = 0.0;
    double battery_temp_sigma_c = 0.0;
    double motor_temp_sigma_c = 0.0;  // each motor its own draw
    bool operator==(const InitialState&) const = default;
  } initial_state;

  struct Fault {  // the surviving efficiency and the growth of a fault's magnitude
    double efficiency_sigma = 0.0;
    // The mean growth per minute; absent: each fault descriptor's own `growth_per_min`.
    std::optional<double> growth_per_min_mean;
    double growth_per_min_sigma = 0.0;
    bool operator==(const Fault&) const = default;
  } fault;

  struct Battery {  // relative: 0.03 = 3 %
    double capacity_rel_sigma = 0.0;
    double resistance_rel_sigma = 0.0;
    bool operator==(const Battery&) const = default;
  } battery;

  struct Motor {
    double heat_transfer_rel_sigma = 0.0;
    bool operator==(const Motor&) const = default;
  } motor;

  struct Wind {  // about the forecast of `environment.wind`
    double speed_sigma_mps = 0.0;
    double direction_sigma_deg = 0.0;
    double gust_sigma_mps = 0.0;        // stationary sd of the Ornstein-Uhlenbeck gust on each component
    double gust_time_constant_s = 30.0; // its correlation time
    bool operator==(const Wind&) const = default;
  } wind;

  struct Ambient {
    double temp_sigma_c = 0.0;
    bool operator==(const Ambient&) const = default;
  } ambient;

  struct ProcessNoise {  // continuous-time random walks: sd of the increment over t seconds is sigma sqrt(t)
    double soc_per_sqrt_s = 0.0;
    double temp_c_per_sqrt_s = 0.0;
    bool operator==(const ProcessNoise&) const = default;
  } process_noise;

  // The allowed failures among `count` samples: floor(risk * count + 1e-9) (docs/formats.md#prediction-under-uncertainty-the-command-line).
  [[nodiscard]] static int allowedFailures(double risk, int count);

  bool operator==(const UncertaintySettings&) const = default;
};

}  // namespace pdm
