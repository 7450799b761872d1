// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/last_straight.h"

#include <cmath>

namespace pdm {

AimedStraight aimLastStraight(const FlightSegment& planned, const Kinematics& from, const Waypoint& target) {
  AimedStraight a;
  a.segment = planned;
  a.heading_rad = from.heading_rad;
  const double dx = target.x_m - from.x_m, dy = target.y_m - from.y_m;
  const double len = std::hypot(dx, dy);
  if (len <= 1.0) {
    a.segment.duration_s = 0.0;
    return a;
  }
  a.heading_rad = std::atan2(dy, dx);
  a.segment.gamma_rad = std::atan((target.z_m - from.z_m) / len);
  a.length_m = len / std::cos(a.segment.gamma_rad);
  a.segment.duration_s = a.length_m / planned.start_speed_mps;
  return a;
}

}  // namespace pdm
