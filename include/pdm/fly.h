// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A rehearsed mission (`pdm fly`, docs/mission_loop.md): the truth vehicle flies the scenario, the fault
// detector watches its telemetry, the decision maker replans on a detected fault and on a deviation from the
// predicted band. The report carries the keys of `fly --json`, the observed telemetry (the columns of
// `fly --csv`) and the event log. A pure function of (scenario, seed, request) unless latency=wall.
#include <cstdint>
#include <map>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "pdm/export.h"
#include "pdm/scenario.h"
#include "pdm/values.h"

namespace pdm::api {

struct FlyRequest {
  Scenario scenario;
  std::string planner;                // the decision maker's; "" = beam
  std::optional<double> risk;         // in (0, 1); default uncertainty.risk
  std::optional<std::uint64_t> seed;  // the truth seed; default simulation.seed
  // As `fly --param`: a planner parameter, or the loop's samples=K, band_samples=N, max_calls=N,
  // latency=wall, risk_aware=false.
  std::map<std::string, std::string> params;
  int threads = 0;        // the decision maker's planner; 0: the machine's
  bool telemetry = true;  // record FlyReport::telemetry
  bool log = true;        // record FlyReport::log
  std::stop_token stop;   // cancels: fly() then throws pdm::Cancelled
};

struct FaultRecord {
  int motor = 0;
  double onset_s = 0.0, efficiency = 0.0, magnitude = 0.0, growth_per_min = 0.0;
};
struct DetectionRecord {
  double t_s = 0.0;
  int motor = 0;
  double efficiency_estimate = 0.0;
  bool false_alarm = false;
};
struct ReplanRecord {
  double t_s = 0.0;
  std::string reason;  // "fault_detected" | "deviation"
  std::vector<int> route;
  double planner_wall_s = 0.0;
};

struct FlyReport {
  std::string outcome;  // "home" or the failure reason
  double reward = 0.0, reward_collected = 0.0;
  std::vector<int> visited;
  double duration_s = 0.0;
  std::uint64_t seed = 0;
  std::vector<FaultRecord> faults;  // the truth schedule, revealed
  std::vector<DetectionRecord> detections;
  std::optional<double> detection_delay_s;
  int false_alarms = 0;
  std::vector<ReplanRecord> replans;
  double soc_rmse = 0.0;
  std::optional<double> efficiency_error;
  double wall_s = 0.0;
  Table telemetry;               // t_s, x_m, y_m, z_m, airspeed_mps, voltage_v, current_a, ... motor2_temp_c
  std::vector<std::string> log;  // JSON Lines, time order
};

// Throws pdm::ConfigurationError for an unknown planner or parameter (where(): its name).
[[nodiscard]] PDM_API FlyReport fly(const FlyRequest& request);

// The JSON object of `pdm fly --json`.
[[nodiscard]] PDM_API std::string toJson(const FlyReport& report, int indent = 2);

}  // namespace pdm::api
