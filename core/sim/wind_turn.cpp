// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/wind_turn.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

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

namespace {

// The Newton solver. Per turn: the circle's centre and the heading's sine and cosine; per angle, the cross
// product of the ground velocity with the line of sight (its sign is the reference's normalised cross's)
// and, for Newton, its derivative.
struct TurnFrame {
  TurnFrame(const WindTurnInput& in_, int sign)
      : in(in_),
        s(sign),
        sin_h(in_.trig_known ? in_.sin_heading : std::sin(in_.heading_rad)),
        cos_h(in_.trig_known ? in_.cos_heading : std::cos(in_.heading_rad)),
        cx(in_.x_m - s * in_.radius_m * sin_h),
        cy(in_.y_m + s * in_.radius_m * cos_h) {}
  const WindTurnInput& in;
  double s, sin_h, cos_h, cx, cy;
};

struct Cross {
  double raw = 0.0;    // ground velocity x line of sight (m^2/s)
  double slope = 0.0;  // d raw / d theta
  double dot = 0.0;    // ground velocity . line of sight
  double dx = 0.0, dy = 0.0, gx = 0.0, gy = 0.0;
  // What rounding of the inputs can change raw by, many times over: below it the sign is not certain.
  [[nodiscard]] double doubt(const WindTurnInput& in) const {
    return 1e-11 * (std::abs(gx) + std::abs(gy) + in.horizontal_speed_mps) *
           (in.radius_m + std::abs(dx) + std::abs(dy));
  }
};

Cross crossAt(const TurnFrame& f, double theta, double sin_p, double cos_p, bool slope) {
  const WindTurnInput& in = f.in;
  const double t = theta / in.rate_radps;
  const double x = f.cx + f.s * in.radius_m * sin_p + in.wind.east_mps * t;
  const double y = f.cy - f.s * in.radius_m * cos_p + in.wind.north_mps * t;
  Cross c;
  c.gx = in.horizontal_speed_mps * cos_p + in.wind.east_mps;
  c.gy = in.horizontal_speed_mps * sin_p + in.wind.north_mps;
  c.dx = in.target_x_m - x;
  c.dy = in.target_y_m - y;
  c.raw = c.gx * c.dy - c.gy * c.dx;
  c.dot = c.gx * c.dx + c.gy * c.dy;
  if (slope) {
    // d(position)/d(theta) is the ground velocity over the turn rate; d(air velocity)/d(theta) turns it.
    const double px = in.radius_m * cos_p + in.wind.east_mps / in.rate_radps;
    const double py = in.radius_m * sin_p + in.wind.north_mps / in.rate_radps;
    const double ggx = -f.s * in.horizontal_speed_mps * sin_p, ggy = f.s * in.horizontal_speed_mps * cos_p;
    c.slope = ggx * c.dy - c.gx * py - ggy * c.dx + c.gy * px;
  }
  return c;
}

Cross exactAt(const TurnFrame& f, double theta, bool slope) {
  const double psi1 = f.in.heading_rad + f.s * theta;
  return crossAt(f, theta, std::sin(psi1), std::cos(psi1), slope);
}

// The sines and cosines of the scan's angles 2 pi k / steps, k = 0..steps.
struct Grid {
  explicit Grid(int steps) {
    for (int k = 0; k <= steps; ++k) {
      const double b = kTwoPi * k / steps;
      sin.push_back(std::sin(b));
      cos.push_back(std::cos(b));
    }
  }
  std::vector<double> sin, cos;
};

const Grid& gridOf(int steps) {
  static const Grid coarse(kCoarseSteps), fine(kFineSteps);
  return steps == kCoarseSteps ? coarse : fine;
}

// raw at grid angle k by angle addition; its sign is exact: where rounding could flip it, raw is evaluated
// exactly.
double rawAt(const TurnFrame& f, const Grid& g, int k, double theta) {
  const double sin_p = f.sin_h * g.cos[k] + f.s * f.cos_h * g.sin[k];
  const double cos_p = f.cos_h * g.cos[k] - f.s * f.sin_h * g.sin[k];
  const Cross c = crossAt(f, theta, sin_p, cos_p, false);
  if (std::abs(c.raw) > c.doubt(f.in)) return c.raw;
  return exactAt(f, theta, false).raw;
}

// The root of raw in [lo, hi] (raw_lo and raw_hi of opposite signs): Newton from the secant's root,
// bisecting whenever a step would leave the bracket. With the cross product there (within 1e-14 rad of
// the root: within 1e-11 m of its aim).
struct Root {
  double theta;
  Cross at;
};
Root newtonRoot(const TurnFrame& f, double lo, double hi, double raw_lo, double raw_hi) {
  const bool lo_negative = raw_lo < 0.0;
  double theta = lo + (hi - lo) * raw_lo / (raw_lo - raw_hi);
  if (!(theta > lo && theta < hi)) theta = 0.5 * (lo + hi);
  for (int i = 0; i < 60; ++i) {
    const Cross c = exactAt(f, theta, true);
    if (c.raw == 0.0) return {theta, c};
    if ((c.raw < 0.0) == lo_negative)
      lo = theta;
    else
      hi = theta;
    const double step = c.raw / c.slope;
    // Converged (quadratically: the next step would be below rounding), whichever end of the bracket
    // theta has just become.
    if (std::abs(step) <= 1e-14) return {theta - step, c};
    double next = theta - step;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo <= 1e-14) return {next, exactAt(f, next, false)};
    theta = next;
  }
  return {theta, exactAt(f, theta, false)};
}

WindTurn newtonScan(const WindTurnInput& in, int sign, int steps) {
  const TurnFrame f(in, sign);
  const Grid& g = gridOf(steps);
  WindTurn out;
  auto rollOut = [&](double theta, const Cross& c) {
    out.found = true;
    out.turn_rad = theta;
    out.straight_m = std::hypot(c.dx, c.dy);
    out.ground_speed_mps = std::hypot(c.gx, c.gy);
    return out;
  };
  // Already pointing at the target: the reference's test, on its normalised cross product (at theta = 0
  // the air heading is the heading itself).
  const Cross start = crossAt(f, 0.0, f.sin_h, f.cos_h, false);
  const double norm = std::max(1e-12, std::hypot(start.dx, start.dy) * std::hypot(start.gx, start.gy));
  if (std::abs(start.raw / norm) < 1e-12 && start.dot > 0.0) return rollOut(0.0, start);
  double prev = start.raw, a = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double b = kTwoPi * k / steps;
    const double raw = rawAt(f, g, k, b);
    if ((prev < 0.0) != (raw < 0.0)) {
      const Root root = newtonRoot(f, a, b, prev, raw);
      if (root.at.dot > 0.0)
        return root.theta >= kTwoPi - 1e-9 ? rollOut(0.0, start) : rollOut(root.theta, root.at);
    }
    a = b;
    prev = raw;
  }
  return out;
}

}  // namespace

WindTurn windTurnToward(const WindTurnInput& in, int sign, TurnSolver solver) {
  auto run = [&](int steps) {
    return solver == TurnSolver::Reference ? scan(in, sign, steps) : newtonScan(in, sign, steps);
  };
  const WindTurn coarse = run(kCoarseSteps);
  return coarse.found ? coarse : run(kFineSteps);
}

}  // namespace pdm
