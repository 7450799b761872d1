// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/segment_kinematics.h"

#include <cmath>

#include "model/atmosphere.h"

namespace pdm {

Kinematics kinematicsAfter(const FlightSegment& seg, const Kinematics& start, double t) {
  Kinematics k = start;
  const double cg = std::cos(seg.gamma_rad);
  const double sg = std::sin(seg.gamma_rad);
  if (seg.kind == SegmentKind::Accelerate || seg.turn_sign == 0) {
    const double s = start.airspeed_mps * t + 0.5 * seg.accel_mps2 * t * t;   // path length
    k.airspeed_mps = start.airspeed_mps + seg.accel_mps2 * t;
    k.x_m += s * cg * std::cos(start.heading_rad);
    k.y_m += s * cg * std::sin(start.heading_rad);
    k.z_m += s * sg;
    return k;
  }
  // Balanced turn: heading rate g tan(phi) / v, horizontal radius v cos(gamma) / rate.
  const double v = start.airspeed_mps;
  const double rate = seg.turn_sign * kGravity_mps2 * std::tan(seg.bank_rad) / v;
  const double r = v * cg / std::abs(rate);
  const double s = seg.turn_sign;
  const double psi0 = start.heading_rad;
  const double cx = start.x_m - s * r * std::sin(psi0);
  const double cy = start.y_m + s * r * std::cos(psi0);
  k.heading_rad = psi0 + rate * t;
  k.x_m = cx + s * r * std::sin(k.heading_rad);
  k.y_m = cy - s * r * std::cos(k.heading_rad);
  k.z_m = start.z_m + v * sg * t;
  return k;
}

}  // namespace pdm
