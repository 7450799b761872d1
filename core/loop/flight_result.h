// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What one rehearsed flight produced (docs/formats.md#flights-and-campaigns, `pdm fly`): outcome, reward, the truth's fault
// schedule revealed, DX's detections, DM's replannings, the typed event log (loop/flight_event.h: no
// wall-clock value, so the same seed gives the same log; loop/flight_log.h writes its JSON Lines), the
// observed telemetry and the estimation errors. Plain data.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "loop/flight_event.h"
#include "loop/mission_outcome.h"
#include "loop/replan_reason.h"
#include "loop/telemetry_sample.h"
#include "sim/simulator.h"
#include "uncertainty/banded_curves.h"

namespace pdm {

struct DetectionRecord {
  double t_s = 0.0;
  int motor = 0;
  double efficiency_estimate = 0.0;
  bool false_alarm = false;  // no truth fault that DX had not found yet had begun by then
};

struct ReplanRecord {
  double t_s = 0.0;
  ReplanReason reason = ReplanReason::FaultDetected;
  std::vector<int> route;
  double planner_wall_s = 0.0;
};

// A predicted band DM stored for a route (the initial route at take-off, then each route it chose): the
// curves of its belief samples from the decision's time on, with the deviation band's quantiles. Kept only
// with FlightOptions::record_bands (the station's Fly mode draws the observed telemetry over them).
struct BandRecord {
  double t_s = 0.0;
  std::vector<int> route;
  std::shared_ptr<const BandedCurves> curves;
};

struct FlightResult {
  std::uint64_t seed = 0;
  MissionOutcome outcome;
  double reward = 0.0;  // the mission reward when home, else 0
  double reward_collected = 0.0;
  std::vector<int> visited;
  double duration_s = 0.0;
  std::vector<TimedFault> faults;  // the truth schedule
  std::vector<DetectionRecord> detections;
  std::optional<double> detection_delay_s;  // first detection minus first onset
  int false_alarms = 0;
  bool isolated_correctly = false;  // the first detection after onset named the failed motor
  std::vector<ReplanRecord> replans;
  std::vector<FlightEvent> events;  // with record_log, in the order they happened
  std::vector<TelemetrySample> telemetry;
  std::vector<BandRecord> bands;            // with record_bands, time order
  // Estimation errors against the truth over the flight (root mean square), and of the efficiency at the
  // detection (null without one).
  double soc_rmse = 0.0;
  std::optional<double> efficiency_error;
  [[nodiscard]] bool home() const { return outcome.kind == MissionOutcome::Kind::Home; }
  [[nodiscard]] bool landed() const { return outcome.landed(); }  // safe, either way
};

}  // namespace pdm
