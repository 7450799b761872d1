// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Detours around geofence zones (docs/simulator.md, "Geofences"): when the predicted track of a leg (turns
// and helix circles included) would come closer than the margin to a zone, the leg is flown through detour
// points instead. Candidates are paths of a visibility graph over the zones' corners pushed outward (inward
// for an inclusion fence's re-entrant corners; a circle by a circumscribed 12-gon) by the margin plus a
// clearance that grows by half a turn radius per try; each candidate is flown as a chain of ordinary legs
// (sim/leg_planner.h: same airspeed and bank as the target, altitude spread along the path) and kept only if
// its whole track keeps the fence; the quickest kept chain wins. No chain: the leg is infeasible (Geofence).
// Borrows the leg planner and the fence, which must outlive it; stateless, thread-safe.
#include <vector>

#include "mission/fence_geometry.h"
#include "sim/flight_segment.h"
#include "sim/vehicle_state.h"
#include "sim/waypoint.h"
#include "sim/wind.h"

namespace pdm {

class LegPlanner;

struct DetourPlan {
  std::vector<Waypoint> vias;  // detour points flown before the target (id 0); empty: the direct leg
  FailureReason failure = FailureReason::None;  // Geofence when no track keeps the fence
  [[nodiscard]] bool ok() const { return failure == FailureReason::None; }
};

// A leg's track as the simulator will fly it from a state (the last straight re-aimed at the target).
struct LegTrace {
  bool breach = false;
  double duration_s = 0.0;
  VehicleState end;  // at the target: its position, the last straight's heading, its airspeed
};

class DetourPlanner {
 public:
  // Clearance beyond the margin that planned tracks keep, so that the flown one (re-aimed, root-found
  // arrivals within a metre) still keeps the margin.
  static constexpr double kPlanningBuffer_m = 1.0;

  DetourPlanner(const LegPlanner& legs, const FenceGeometry& fence, const WindVector& wind)
      : legs_(&legs), fence_(&fence), wind_(wind) {}

  [[nodiscard]] DetourPlan plan(const VehicleState& start, const Waypoint& target) const;
  // The track of `plan` (planned from `start` to `target`) checked against the fence.
  [[nodiscard]] LegTrace trace(const VehicleState& start, const LegPlan& plan, const Waypoint& target) const;

 private:
  struct Chain {
    bool ok = false;
    double duration_s = 0.0;
    std::vector<Waypoint> vias;
  };
  [[nodiscard]] Chain fly(const VehicleState& start, const Waypoint& target,
                          const std::vector<Vec2>& path) const;
  [[nodiscard]] std::vector<Vec2> corners(double offset_m) const;

  const LegPlanner* legs_;
  const FenceGeometry* fence_;
  WindVector wind_;
};

}  // namespace pdm
