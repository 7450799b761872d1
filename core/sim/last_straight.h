// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The last straight of a leg, re-aimed from where the turn really ended: the heading and the climb angle
// that meet the target, so that rounding in the turn never makes the aircraft miss it. In a steady wind the
// straight holds the ground track to the target: the air heading crabs by asin(crosswind / v_h) and the
// ground speed along the track is sqrt(v_h^2 - crosswind^2) + headwind component. The simulator flies it;
// the exact planner's bound prices the same segment.
#include "sim/flight_segment.h"
#include "sim/segment_kinematics.h"
#include "sim/waypoint.h"
#include "sim/wind.h"

namespace pdm {

struct AimedStraight {
  FlightSegment segment;  // gamma_rad and duration_s set (duration 0 when already at the target)
  double heading_rad = 0.0;
  double length_m = 0.0;  // along the path to the target (the ground track in wind); 0 when within a metre
  double ground_speed_mps = 0.0;  // along the track (the airspeed's path speed in calm air)
  bool wind_failure = false;      // in wind: no crab holds the track at more than 1 m/s over the ground
  [[nodiscard]] bool aimed() const { return length_m > 0.0; }
};

// Crab angle and along-track ground speed of an air path of horizontal speed v_h on a track in direction
// track_rad, in wind w; speed <= 0 when the crosswind is at least v_h.
struct Crab {
  double air_heading_rad = 0.0;
  double ground_speed_mps = 0.0;
};
[[nodiscard]] Crab crabOnTrack(double track_rad, double v_h, const WindVector& w);

// The same crab in two steps, for a track flown cell by cell of gusts: the air velocity's components along
// the unit track (ux, uy) and to its left, whose heading (an atan2) is taken only when someone asks.
struct CrabVector {
  bool holds = false;    // the crosswind is below v_h (otherwise the heading is the track's)
  double forward = 0.0;  // along the track, air-relative
  double cross = 0.0;    // the crosswind toward the track's left, which the air velocity cancels
  double ground_speed_mps = -1.0;
};
[[nodiscard]] CrabVector crabVector(double ux, double uy, double v_h, const WindVector& w);
[[nodiscard]] double crabHeading(const CrabVector& c, double ux, double uy, double track_rad);

[[nodiscard]] AimedStraight aimLastStraight(const FlightSegment& planned, const Kinematics& from,
                                            const Waypoint& target, const WindVector& wind = {});

}  // namespace pdm
