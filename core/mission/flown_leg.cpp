// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/flown_leg.h"

#include <algorithm>

#include "sim/state_indices.h"

namespace pdm {

LegOutcome flyLoggedLeg(Simulator& sim, const VehicleState& start, const Waypoint& target, int from_id,
                        Trajectory* record, std::vector<FlownLeg>* log) {
  if (!log) return sim.flyLeg(start, target, record);
  // min_margin only ever enters a minimum, so restarting it here and taking the minimum with the flight's
  // running value afterwards changes nothing else.
  VehicleState leg_start = start;
  leg_start.min_margin = marginIndex(sim.model(), start);
  LegOutcome out = sim.flyLeg(leg_start, target, record);
  const double leg_margin = out.end.min_margin;
  out.end.min_margin = std::min(start.min_margin, leg_margin);
  log->push_back({from_id, target, start, out.end, out.failure, leg_margin, out.detour});
  return out;
}

}  // namespace pdm
