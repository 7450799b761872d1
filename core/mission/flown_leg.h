// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One leg of a simulated flight as the flight functions (mission/mission_flight.h) log it: the waypoint
// left, the target, the state when the leg began and when it ended (arrival or failure), and the leg's own
// margin. Enough to fly any part of the leg again (Simulator::flyLegFor from `start`), which the point of
// no return needs, and to tabulate the legs. Plain data.
#include <vector>

#include "sim/waypoint.h"
#include "sim/simulator.h"

namespace pdm {

struct FlownLeg {
  int from_id = 0;  // the waypoint left; 0 when the leg began where the flight began (e.g. the fault point)
  Waypoint target;
  VehicleState start;  // as the leg began
  VehicleState end;    // at arrival, or at the failure
  FailureReason failure = FailureReason::None;
  // min over this leg alone (start to end) of min(h_e, h_h) at the simulator's evaluation points; the
  // minimum over a flight's legs is the flight's margin (VehicleState::min_margin).
  double margin = 1.0;
  std::vector<Waypoint> detour;  // the detour points flown through before the target (geofence)
  [[nodiscard]] bool arrived() const { return failure == FailureReason::None; }
};

// Flies start -> target like Simulator::flyLeg and, when `log` is given, appends the leg to it. The result
// is the simulator's, unchanged: the leg's own margin is found by restarting the running minimum at the
// leg's start and folding it back into the flight's afterwards.
LegOutcome flyLoggedLeg(Simulator& sim, const VehicleState& start, const Waypoint& target, int from_id,
                        Trajectory* record, std::vector<FlownLeg>* log);

}  // namespace pdm
