// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/last_straight.h"

#include <algorithm>
#include <cmath>

namespace pdm {

CrabVector crabVector(double ux, double uy, double v_h, const WindVector& w) {
  const double along = w.east_mps * ux + w.north_mps * uy;
  const double cross = -w.east_mps * uy + w.north_mps * ux;  // toward the left of the track
  CrabVector c;
  if (!(std::abs(cross) < v_h)) return c;
  c.holds = true;
  c.forward = std::sqrt(v_h * v_h - cross * cross);
  c.cross = cross;
  c.ground_speed_mps = c.forward + along;
  return c;
}

double crabHeading(const CrabVector& c, double ux, double uy, double track_rad) {
  // The air velocity cancels the crosswind: forward along the track, -cross to its left.
  return c.holds ? std::atan2(c.forward * uy - c.cross * ux, c.forward * ux + c.cross * uy) : track_rad;
}

Crab crabOnTrack(double track_rad, double v_h, const WindVector& w) {
  const double ux = std::cos(track_rad), uy = std::sin(track_rad);
  const CrabVector v = crabVector(ux, uy, v_h, w);
  return {crabHeading(v, ux, uy, track_rad), v.ground_speed_mps};
}

namespace {

// Tracks the ground line to the target: crabs into the wind, with the climb angle in the air mass that
// spreads dz over the flight time, which itself depends on it (a fixed-point iteration).
void aimInWind(AimedStraight& a, double dx, double dy, double len, double dz, const WindVector& wind) {
  const double track = std::atan2(dy, dx);
  const double v = a.segment.start_speed_mps;
  double gamma = std::atan(dz / len);
  Crab c;
  for (int i = 0; i <= 8; ++i) {
    c = crabOnTrack(track, v * std::cos(gamma), wind);
    if (!(c.ground_speed_mps > 1.0)) {
      a.wind_failure = true;
      return;
    }
    if (i < 8) gamma = std::asin(std::clamp(dz * c.ground_speed_mps / (v * len), -0.9, 0.9));
  }
  a.heading_rad = c.air_heading_rad;
  a.length_m = len;
  a.ground_speed_mps = c.ground_speed_mps;
  a.segment.gamma_rad = gamma;
  a.segment.duration_s = len / c.ground_speed_mps;
  a.segment.tracks_ground = true;
  a.segment.track_heading_rad = track;
  a.segment.track_length_m = len;
  a.segment.track_climb_m = dz;
}

}  // namespace

AimedStraight aimLastStraight(const FlightSegment& planned, const Kinematics& from, const Waypoint& target,
                              const WindVector& wind) {
  AimedStraight a;
  a.segment = planned;
  a.heading_rad = from.heading_rad;
  const double dx = target.x_m - from.x_m, dy = target.y_m - from.y_m;
  const double len = std::hypot(dx, dy);
  if (len <= 1.0) {
    a.segment.duration_s = 0.0;
    return a;
  }
  const double dz = target.z_m - from.z_m;
  if (!wind.calm()) {
    aimInWind(a, dx, dy, len, dz, wind);
    return a;
  }
  a.heading_rad = std::atan2(dy, dx);
  a.segment.gamma_rad = std::atan(dz / len);
  a.length_m = len / std::cos(a.segment.gamma_rad);
  a.segment.duration_s = a.length_m / planned.start_speed_mps;
  a.ground_speed_mps = planned.start_speed_mps;
  return a;
}

}  // namespace pdm
