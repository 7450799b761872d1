// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Flies one mission of the loop (docs/mission_loop.md, paper Figure 1): the truth vehicle sends telemetry on
// the sensors' grid; DX (the fault detector) and the belief filter read it; DM replans on a detected fault
// and on the deviation trigger; each new route reaches the vehicle dm.latency_s of mission time after the
// decision (or the planner's wall time with `latency_wall`, which is then not reproducible), the vehicle
// holding its route meanwhile. The runner is the rehearsal's referee: it alone sees both the truth and the
// observations, to log and score; DX and DM get only telemetry. `open_loop` is the paper's setting: the
// fault known exactly at its onset, one replanning, no deviation trigger. A pure function of (scenario,
// seed, options) unless `latency_wall`; results do not depend on the thread count.
#include <cstdint>
#include <stdexcept>

#include "loop/belief_filter.h"
#include "loop/decision_maker.h"
#include "loop/fault_detector.h"
#include "loop/flight_result.h"
#include "mission/scenario.h"

namespace pdm {

struct FlightOptions {
  DecisionMakerOptions dm;  // planner, risk, samples, threads (seed and settings filled per flight)
  FaultDetectorOptions dx;
  BeliefFilterOptions filter;
  bool open_loop = false;
  bool latency_wall = false;
  bool record_telemetry = true;
  bool record_log = true;     // FlightResult::events (the event log; the JSON Lines are written from it)
  bool record_bands = false;  // FlightResult::bands: DM's stored band of every route (the open loop
                              // computes its bands only then: it never consults the trigger)
  // requestStop() from any thread (the station's Cancel) ends the flight at its next telemetry sample and
  // stops a replanning in progress; flyMission then throws FlightCancelled.
  StopCondition stop;
};

// What flyMission throws when options.stop was requested: the flight was given up, nothing to score.
class FlightCancelled : public std::runtime_error {
 public:
  FlightCancelled() : std::runtime_error("the flight was cancelled") {}
};

// Throws std::invalid_argument for a scenario the loop cannot fly (no home, bad rates) or bad options, and
// FlightCancelled once options.stop is requested.
[[nodiscard]] FlightResult flyMission(const Scenario& scenario, std::uint64_t seed,
                                      const FlightOptions& options);

}  // namespace pdm
