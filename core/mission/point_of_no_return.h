// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The point of no return of a simulated flight (docs/formats.md#command-line): the end of the first interval after
// `from_t_s` (the fault's onset, or take-off) in which a direct return home - one leg from the predicted
// state straight to waypoint 1 under its constraints - is still predicted to get home.
//
// Sampling: the flight is probed every `scan_step_s` (the simulator's dt by default) from from_t_s, and at
// its failure when it fails; the state at a probe is the leg flown again from its start for the time
// needed (Simulator::flyLegFor, the same leg plan as the flight). At the first probe that fails after one
// that succeeded, the bracket is bisected until it is at most `resolution_s` wide, and the last time that
// succeeded is reported: a direct return from the reported point gets home, one from a point up to
// resolution_s later may not. A gap narrower than a scan step between two succeeding probes is not seen.
// If the returns succeed up to the end of a failing flight, the point is the failure; up to home after a
// later start, the landing; from every probe of a flight that gets home: Always; from none: Never.
// Uses the caller's simulator (its faults set as for the flight); not thread-safe across one simulator.
#include <vector>

#include "mission/flown_leg.h"
#include "sim/simulator.h"

namespace pdm {

struct PointOfNoReturn {
  enum class Kind { Never, At, Always };
  Kind kind = Kind::Never;
  double t_s = 0.0, x_m = 0.0, y_m = 0.0;  // Kind::At only: mission time and position
  long direct_returns = 0;                 // direct returns simulated to find it (its cost)
  bool operator==(const PointOfNoReturn&) const = default;
};

struct NoReturnOptions {
  double scan_step_s = 0.0;   // > 0 replaces the simulator's dt between probes
  double resolution_s = 1.0;  // width of the final bracket; > 0
};

// `legs` is the flight in order (mission_flight.h logs it); `home` the waypoint to return to.
[[nodiscard]] PointOfNoReturn findPointOfNoReturn(Simulator& sim, const Waypoint& home,
                                                  const std::vector<FlownLeg>& legs, double from_t_s,
                                                  const NoReturnOptions& options = {});

// The predicted state at mission time t_s of a logged flight (t_s within it), with a fault whose onset is
// exactly t_s applied, as the flight itself would have it a moment later.
[[nodiscard]] VehicleState stateOfFlightAt(Simulator& sim, const std::vector<FlownLeg>& legs, double t_s);

}  // namespace pdm
