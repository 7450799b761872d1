// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One piece of a leg in which acceleration, bank angle and flight-path angle are constant (paper Section 6):
// a level speed change, a straight line, helix circles, or the turn toward the target. Plain data.
#include <vector>

#include "sim/failure_reason.h"

namespace pdm {

enum class SegmentKind { Accelerate, Straight, Helix, Turn };

struct FlightSegment {
  SegmentKind kind = SegmentKind::Straight;
  double duration_s = 0.0;
  double start_speed_mps = 0.0;
  double accel_mps2 = 0.0;      // Accelerate only
  double gamma_rad = 0.0;
  double bank_rad = 0.0;        // 0 unless turning
  int turn_sign = 0;            // +1 left (counter-clockwise), -1 right, 0 straight
  double density_kgpm3 = 1.225; // at the segment's mean altitude (held constant within it)
  double kinematic_viscosity_m2ps = 1.46e-5;
  bool ends_at_target = false;  // the last segment: ends when the target waypoint is passed
  // In wind, the last straight holds its ground track toward the target, crabbed (sim/last_straight.h):
  bool tracks_ground = false;
  double track_heading_rad = 0.0;  // direction of the ground track, from east counter-clockwise
  double track_length_m = 0.0;     // horizontal ground length to the target
  double track_climb_m = 0.0;      // altitude change along it, spread over the ground distance
};

struct LegPlan {
  std::vector<FlightSegment> segments;
  double duration_s = 0.0;
  FailureReason failure = FailureReason::None;   // Stall or Thrust when the leg cannot be flown at all
  [[nodiscard]] bool ok() const { return failure == FailureReason::None; }
};

}  // namespace pdm
