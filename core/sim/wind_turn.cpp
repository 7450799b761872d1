// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/wind_turn.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

// The Newton solver's scan of one direction, resumable at each bracket with a sign change, so that a
// caller can stop at the first bracket (WindTurnScan) and later go on exactly where newtonScan would.
class NewtonScanner {
 public:
  // `certify`: also check, bracket by bracket, that the cross product has no zero at all between grid
  // angles where its sign does not change (see clear()).
  NewtonScanner(const WindTurnInput& in, int sign, int steps, bool certify = false)
      : f_(in, sign),
        g_(gridOf(steps)),
        steps_(steps),
        start_(crossAt(f_, 0.0, f_.sin_h, f_.cos_h, false)),
        certify_(certify) {
    if (certify) slope_bound_ = slopeBound();
    // Already pointing at the target: the reference's test, on its normalised cross product (at theta = 0
    // the air heading is the heading itself).
    const double norm = std::max(1e-12, std::hypot(start_.dx, start_.dy) * std::hypot(start_.gx, start_.gy));
    aimed_ = std::abs(start_.raw / norm) < 1e-12 && start_.dot > 0.0;
    prev_ = start_.raw;
  }
  [[nodiscard]] bool aimed() const { return aimed_; }
  // Advances to the next bracket [a(), b()] whose ends' cross products differ in sign; false at the end.
  bool nextBracket() {
    if (pending_) {  // the bracket found last time has been used: step past it
      a_ = b_;
      prev_ = raw_;
      pending_ = false;
    }
    for (; k_ <= steps_; ++k_) {
      const double b = kTwoPi * k_ / steps_;
      const double raw = rawAt(f_, g_, k_, b);
      if ((prev_ < 0.0) != (raw < 0.0)) {
        b_ = b;
        raw_ = raw;
        pending_ = true;
        ++k_;
        return true;
      }
      // No sign change: no zero inside either when |raw| cannot fall to 0 between the two angles.
      if (certify_ && !(std::abs(prev_) + std::abs(raw) > 1.01 * slope_bound_ * kTwoPi / steps_))
        clear_ = false;
      a_ = b;
      prev_ = raw;
    }
    return false;
  }
  // |d raw / d theta| <= slopeBound() over the whole circle: the ground velocity g turns at v_h per radian,
  // the position moves by r + |w| / rate per radian, and the line of sight d = target - position is at
  // most |target - C0| + r + 2 pi |w| / rate long; d raw = g' x d + g x d'.
  [[nodiscard]] double slopeBound() const {
    const WindTurnInput& in = f_.in;
    const double w = std::hypot(in.wind.east_mps, in.wind.north_mps);
    const double d_max =
        std::hypot(in.target_x_m - f_.cx, in.target_y_m - f_.cy) + in.radius_m + kTwoPi * w / in.rate_radps;
    return in.horizontal_speed_mps * d_max +
           (in.horizontal_speed_mps + w) * (in.radius_m + w / in.rate_radps);
  }
  // Certified (with `certify`): the cross product has no zero from 0 to a() (the brackets scanned so far).
  [[nodiscard]] bool clear() const { return certify_ && clear_; }
  // Certified: no zero within 1e-6 rad before 2 pi (whose root would mean a roll-out at 0).
  [[nodiscard]] bool clearAtFullCircle() const {
    const Cross end = crossAt(f_, kTwoPi, f_.sin_h, f_.cos_h, false);
    return std::abs(end.raw) > 1.01 * slope_bound_ * 1e-6;
  }
  [[nodiscard]] double a() const { return a_; }
  [[nodiscard]] double b() const { return b_; }
  [[nodiscard]] Root root() const { return newtonRoot(f_, a_, b_, prev_, raw_); }
  [[nodiscard]] const TurnFrame& frame() const { return f_; }
  [[nodiscard]] const Cross& start() const { return start_; }

 private:
  TurnFrame f_;
  const Grid& g_;
  int steps_;
  Cross start_;
  bool certify_ = false, clear_ = true;
  double slope_bound_ = 0.0;
  bool aimed_ = false;
  int k_ = 1;
  double a_ = 0.0, b_ = 0.0, prev_ = 0.0, raw_ = 0.0;
  bool pending_ = false;
};

WindTurn rollOutAt(double theta, const Cross& c) {
  WindTurn out;
  out.found = true;
  out.turn_rad = theta;
  out.straight_m = std::hypot(c.dx, c.dy);
  out.ground_speed_mps = std::hypot(c.gx, c.gy);
  return out;
}

// From the scanner's present state on: the first bracket whose root heads toward the target.
WindTurn finishScan(NewtonScanner& sc, bool bracket_ready) {
  if (sc.aimed()) return rollOutAt(0.0, sc.start());
  while (bracket_ready || sc.nextBracket()) {
    bracket_ready = false;
    const Root root = sc.root();
    if (root.at.dot > 0.0)
      return root.theta >= kTwoPi - 1e-9 ? rollOutAt(0.0, sc.start()) : rollOutAt(root.theta, root.at);
  }
  return {};
}

WindTurn newtonScan(const WindTurnInput& in, int sign, int steps) {
  NewtonScanner sc(in, sign, steps);
  return finishScan(sc, false);
}

}  // namespace

WindTurn windTurnToward(const WindTurnInput& in, int sign, TurnSolver solver) {
  auto run = [&](int steps) {
    return solver == TurnSolver::Reference ? scan(in, sign, steps) : newtonScan(in, sign, steps);
  };
  const WindTurn coarse = run(kCoarseSteps);
  return coarse.found ? coarse : run(kFineSteps);
}

namespace {

// A lower bound on the duration of whatever roll-out windTurnToward finds for the scanner's direction, from
// the start a of its coarse scan's first bracket with a sign change (see quickerWindTurn); 0 when nothing
// is certain.
double durationLowerBound(const NewtonScanner& sc, bool bracket) {
  if (sc.aimed() || !bracket || !sc.clear() || !sc.clearAtFullCircle()) return 0.0;
  const WindTurnInput& in = sc.frame().in;
  const double w = std::hypot(in.wind.east_mps, in.wind.north_mps);
  const double ex = in.target_x_m - sc.frame().cx, ey = in.target_y_m - sc.frame().cy;
  const double centre = std::hypot(ex, ey);
  // The ground speed at roll-out: g = v_h u + w points along the line of sight d, so |g| <= v_h + w . d^;
  // d^ is within delta of the direction from C0 to the target, every position being within
  // r + |w| 2 pi / rate of C0.
  double gs_max = in.horizontal_speed_mps + w;
  const double reach = in.radius_m + w * kTwoPi / in.rate_radps;
  if (w > 0.0 && centre > 1.01 * reach) {
    const double delta = std::asin(reach / centre) * (1.0 + 1e-6) + 1e-9;
    const double phi0 =
        std::acos(std::clamp((in.wind.east_mps * ex + in.wind.north_mps * ey) / (w * centre), -1.0, 1.0));
    gs_max = std::min(gs_max, in.horizontal_speed_mps + w * std::cos(std::max(0.0, phi0 - delta)) + 1e-9);
  }
  if (!(gs_max > 0.0)) return 0.0;
  // f(t) = t + (|target - C0| - |w| t - r)^+ / gs_max over the roll-out's t in [a / rate, 2 pi / rate]:
  // slopes 1 - |w| / gs_max, then 1, so its least is at an end or at the kink.
  const double t_lo = std::max(0.0, sc.a() - 1e-9) / in.rate_radps, t_hi = kTwoPi / in.rate_radps;
  auto f = [&](double t) { return t + std::max(0.0, centre - w * t - in.radius_m) / gs_max; };
  double bound = std::min(f(t_lo), f(t_hi));
  if (w > 0.0) bound = std::min(bound, f(std::clamp((centre - in.radius_m) / w, t_lo, t_hi)));
  return std::max(0.0, bound * (1.0 - 1e-9) - 1e-9);
}

}  // namespace

// Why pruning keeps the choice. The scan certifies, from the grid values it computes anyway and the bound
// on the cross product's slope, that the cross product has no zero at all from 0 to the start a of the
// first bracket with a sign change (|raw| at two grid angles cannot both fall to 0 in between when their
// sum exceeds slope x step), and none within 1e-6 rad before 2 pi (a root there would mean a roll-out at 0).
// Then every roll-out of the direction, the coarse scan's or the fine one's, has an angle theta >= a (up to
// Newton's last step, 1e-14 rad). Its position is on a circle of radius r about the centre C0 + w t,
// t = theta / rate, so the straight is >= |target - C0| - |w| t - r; its ground speed is at most gs_max
// (durationLowerBound). The duration t + straight / ground speed is then >= the least over t in
// [a / rate, 2 pi / rate] of t + (|target - C0| - |w| t - r)^+ / gs_max. A direction whose bound exceeds
// the other's accepted duration cannot be chosen (the choice takes the strictly quicker, ties to the left),
// so its root is never needed.
WindTurnChoice quickerWindTurn(const WindTurnInput& in, double before_s, double min_ground_speed_mps,
                               TurnSolver solver, bool prune) {
  WindTurnChoice out;
  auto accepted = [&](const WindTurn& t) { return t.found && t.ground_speed_mps > min_ground_speed_mps; };
  auto take = [&](int sign, const WindTurn& t) {
    if (!accepted(t)) return;
    const double time = before_s + t.duration_s(in);
    if (!(time < (out.found ? out.duration_s : std::numeric_limits<double>::infinity()))) return;
    out.found = true;
    out.sign = sign;
    out.turn = t;
    out.duration_s = time;
  };
  if (solver == TurnSolver::Reference || !prune) {
    for (int sign : {+1, -1}) take(sign, windTurnToward(in, sign, solver));
    return out;
  }
  NewtonScanner left(in, +1, kCoarseSteps, true), right(in, -1, kCoarseSteps, true);
  const bool left_bracket = !left.aimed() && left.nextBracket();
  const bool right_bracket = !right.aimed() && right.nextBracket();
  const double left_lb = durationLowerBound(left, left_bracket);
  const double right_lb = durationLowerBound(right, right_bracket);
  // Exactly windTurnToward: the coarse scan continued, the fine one when it found nothing.
  auto solve = [&](NewtonScanner& sc, bool bracket, int sign) {
    const WindTurn coarse = finishScan(sc, bracket);
    return coarse.found ? coarse : newtonScan(in, sign, kFineSteps);
  };
  // The direction that may be quicker first; the other only when its bound does not rule it out.
  const bool left_first = left_lb <= right_lb;
  WindTurn first = left_first ? solve(left, left_bracket, +1) : solve(right, right_bracket, -1);
  const double other_lb = left_first ? right_lb : left_lb;
  const bool skip_other = accepted(first) && before_s + other_lb > before_s + first.duration_s(in);
  WindTurn second;
  if (!skip_other) second = left_first ? solve(right, right_bracket, -1) : solve(left, left_bracket, +1);
  // Offered in the unpruned order (left, then right), so ties go the same way.
  if (left_first) {
    take(+1, first);
    if (!skip_other) take(-1, second);
  } else {
    if (!skip_other) take(+1, second);
    take(-1, first);
  }
  return out;
}

double windTurnDurationLowerBound(const WindTurnInput& in, int sign) {
  NewtonScanner sc(in, sign, kCoarseSteps, true);
  const bool bracket = !sc.aimed() && sc.nextBracket();
  return durationLowerBound(sc, bracket);
}

}  // namespace pdm
