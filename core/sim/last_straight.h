// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The last straight of a leg, re-aimed from where the turn really ended: the heading and the climb angle
// that meet the target, so that rounding in the turn never makes the aircraft miss it. The simulator flies
// it; the exact planner's bound prices the same segment.
#include "mission/waypoint.h"
#include "sim/flight_segment.h"
#include "sim/segment_kinematics.h"

namespace pdm {

struct AimedStraight {
  FlightSegment segment;  // gamma_rad and duration_s set (duration 0 when already at the target)
  double heading_rad = 0.0;
  double length_m = 0.0;  // along the path to the target; 0 when within a metre of it horizontally
  [[nodiscard]] bool aimed() const { return length_m > 0.0; }
};

[[nodiscard]] AimedStraight aimLastStraight(const FlightSegment& planned, const Kinematics& from,
                                            const Waypoint& target);

}  // namespace pdm
