// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The figures of `pdm bench loop` (issue 11, item 6) from seeded flights: per DM mode P(home) with its
// one-sided 95 % Clopper-Pearson lower bound and the mean reward; and DX's record: detection delay (median,
// p95), isolation accuracy, false alarms on healthy flights (and per flight hour), the filter's SoC error
// and DX's efficiency error. Pure functions of the flights.
#include <optional>
#include <string>
#include <vector>

#include "loop/flight_result.h"

namespace pdm {

struct ModeStatistics {
  std::string mode;
  int runs = 0;
  int home = 0;
  double p_home = 0.0;
  double p_home_lower = 0.0;
  double reward_mean = 0.0;
  double replans_per_flight = 0.0;
};

struct DetectionStatistics {
  int faulty_flights = 0;
  int detected = 0;  // detections after an onset
  std::optional<double> delay_p50_s, delay_p95_s, delay_max_s;
  double isolation_accuracy = 0.0;  // share of the detected with the right motor
  int healthy_flights = 0;
  int false_alarms = 0;  // on the healthy flights
  double healthy_hours = 0.0;
  double soc_rmse_mean = 0.0;  // over the faulty flights
  std::optional<double> efficiency_abs_error_mean;
};

[[nodiscard]] ModeStatistics modeStatistics(const std::string& mode,
                                            const std::vector<FlightResult>& flights);
[[nodiscard]] DetectionStatistics detectionStatistics(const std::vector<FlightResult>& faulty,
                                                      const std::vector<FlightResult>& healthy);

}  // namespace pdm
