// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/wind_turn.h"

#include <cmath>
#include <numbers>

namespace pdm {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Brackets of 15 degrees find the roll-out in all but near-tangent geometries (the two crossings of the
// line through the target then fall into one bracket); those are scanned again eight times finer.
constexpr int kCoarseSteps = 24;
constexpr int kFineSteps = 192;

struct Aim {
  double cross = 0.0;  // ground velocity x line of sight: 0 when it points along the line
  double dot = 0.0;    // > 0 when it points toward the target, not away
  double dist = 0.0;
  double speed = 0.0;
};

Aim aimAt(const WindTurnInput& in, int sign, double theta) {
  const double s = sign;
  const double psi1 = in.heading_rad + s * theta;
  const double t = theta / in.rate_radps;
  const double cx = in.x_m - s * in.radius_m * std::sin(in.heading_rad);
  const double cy = in.y_m + s * in.radius_m * std::cos(in.heading_rad);
  const double x = cx + s * in.radius_m * std::sin(psi1) + in.wind.east_mps * t;
  const double y = cy - s * in.radius_m * std::cos(psi1) + in.wind.north_mps * t;
  const double gx = in.horizontal_speed_mps * std::cos(psi1) + in.wind.east_mps;
  const double gy = in.horizontal_speed_mps * std::sin(psi1) + in.wind.north_mps;
  const double dx = in.target_x_m - x, dy = in.target_y_m - y;
  Aim a;
  a.dist = std::hypot(dx, dy);
  a.speed = std::hypot(gx, gy);
  // Normalised, so the sign change is found on the direction alone.
  const double norm = std::max(1e-12, a.dist * a.speed);
  a.cross = (gx * dy - gy * dx) / norm;
  a.dot = (gx * dx + gy * dy) / norm;
  return a;
}

}  // namespace

namespace {

WindTurn scan(const WindTurnInput& in, int sign, int steps) {
  WindTurn out;
  auto rollOut = [&](double theta) {
    const Aim a = aimAt(in, sign, theta);
    out.found = true;
    out.turn_rad = theta;
    out.straight_m = a.dist;
    out.ground_speed_mps = a.speed;
    return out;
  };
  Aim prev = aimAt(in, sign, 0.0);
  if (std::abs(prev.cross) < 1e-12 && prev.dot > 0.0) return rollOut(0.0);
  double a = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double b = kTwoPi * k / steps;
    const Aim next = aimAt(in, sign, b);
    if ((prev.cross < 0.0) != (next.cross < 0.0)) {
      // Regula falsi with the Illinois modification: superlinear and always inside the bracket.
      double lo = a, hi = b, f_lo = prev.cross, f_hi = next.cross;
      int side = 0;
      double theta = 0.5 * (lo + hi);
      for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
        theta = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        const double f = aimAt(in, sign, theta).cross;
        if ((f < 0.0) == (f_lo < 0.0)) {
          lo = theta;
          f_lo = f;
          if (side == -1) f_hi *= 0.5;
          side = -1;
        } else {
          hi = theta;
          f_hi = f;
          if (side == +1) f_lo *= 0.5;
          side = +1;
        }
        if (f == 0.0) break;
      }
      // The line through the target is crossed twice per circle: once heading toward it, once away.
      if (aimAt(in, sign, theta).dot > 0.0) return rollOut(theta >= kTwoPi - 1e-9 ? 0.0 : theta);
    }
    a = b;
    prev = next;
  }
  return out;
}

}  // namespace

WindTurn windTurnToward(const WindTurnInput& in, int sign) {
  const WindTurn coarse = scan(in, sign, kCoarseSteps);
  return coarse.found ? coarse : scan(in, sign, kFineSteps);
}

}  // namespace pdm
