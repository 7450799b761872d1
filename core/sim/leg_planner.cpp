// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/leg_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "model/atmosphere.h"
#include "sim/wind_turn.h"

namespace pdm {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double wrapPositive(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}

// Lengths are those of the air path (the ground path too in calm air).
struct TurnGeometry {
  int sign = 1;
  double extension_m = 0.0;   // straight flight before the turn (target inside the circle)
  double turn_rad = 0.0;
  double straight_m = 0.0;
  bool wind_failure = false;  // no crabbed straight reaches the target at more than 1 m/s over the ground
  [[nodiscard]] double horizontal(double r) const { return extension_m + r * turn_rad + straight_m; }
};

// The slowest along-track ground speed a leg may have: a wind that leaves less stops the aircraft.
constexpr double kMinGroundSpeed_mps = 1.0;
// Tries of a straight extension before the turn when no roll-out exists (target inside the drifting circle).
constexpr int kExtensionTries = 5;

// The turn geometry in a steady wind, from (px, py) at air heading psi, after `drift_s` seconds of drift
// already flown in place (helix circles). The quicker direction wins.
TurnGeometry windTurnGeometry(double px, double py, double psi, double r, double rate, double v_h,
                              const WindVector& w, double bx, double by, TurnSolver solver) {
  TurnGeometry best;
  best.wind_failure = true;
  double best_time = std::numeric_limits<double>::infinity();
  double extension = 0.0;
  const double sin_psi = std::sin(psi), cos_psi = std::cos(psi);
  for (int attempt = 0; attempt < kExtensionTries && best.wind_failure; ++attempt) {
    const double t_ext = extension / v_h;
    WindTurnInput in{px + extension * cos_psi + w.east_mps * t_ext,
                     py + extension * sin_psi + w.north_mps * t_ext,
                     psi, r, rate, v_h, w, bx, by};
    in.trig_known = true;
    in.sin_heading = sin_psi;
    in.cos_heading = cos_psi;
    for (int sign : {+1, -1}) {
      const WindTurn t = windTurnToward(in, sign, solver);
      if (!t.found || !(t.ground_speed_mps > kMinGroundSpeed_mps)) continue;
      const double time = t_ext + t.duration_s(in);
      if (time < best_time) {
        best_time = time;
        best.sign = sign;
        best.extension_m = extension;
        best.turn_rad = t.turn_rad;
        best.straight_m = v_h * t.straight_m / t.ground_speed_mps;  // the air path flown meanwhile
        best.wind_failure = false;
      }
    }
    extension = extension == 0.0 ? r : 2.0 * extension;
  }
  return best;
}

// Turn of radius r in direction `sign` from (px, py) heading `psi` toward (bx, by).
TurnGeometry turnToward(double px, double py, double psi, double r, int sign, double bx, double by) {
  TurnGeometry g;
  g.sign = sign;
  const double ux = std::cos(psi), uy = std::sin(psi);
  double cx = px - sign * r * uy, cy = py + sign * r * ux;   // circle centre on the turning side
  double wx = bx - cx, wy = by - cy;
  double d2 = wx * wx + wy * wy;
  if (d2 < r * r * (1.0 + 1e-9)) {
    // Inside the circle: fly straight until the tangent exists (a metre of margin).
    const double wu = wx * ux + wy * uy;
    g.extension_m = wu + std::sqrt(std::max(0.0, wu * wu - d2 + r * r)) + 1.0;
    px += g.extension_m * ux;
    py += g.extension_m * uy;
    cx += g.extension_m * ux;
    cy += g.extension_m * uy;
    wx = bx - cx;
    wy = by - cy;
    d2 = wx * wx + wy * wy;
  }
  const double d = std::sqrt(d2);
  const double theta = std::atan2(wy, wx);
  const double beta0 = psi - sign * 0.5 * std::numbers::pi;   // angular position of the vehicle on the circle
  const double beta_t = theta - sign * std::acos(std::min(1.0, r / d));
  g.turn_rad = wrapPositive(sign * (beta_t - beta0));
  if (g.turn_rad > kTwoPi - 1e-9) g.turn_rad = 0.0;   // already pointing at the target
  g.straight_m = std::sqrt(std::max(0.0, d2 - r * r));
  return g;
}

}  // namespace

double LegPlanner::climbLimit(double airspeed_mps, double bank_rad, double altitude_amsl_m,
                              const DriveConfig& drive) const {
  const VehicleParams& p = model_->params();
  FlightCondition fc{airspeed_mps, 0.0, bank_rad, altitude_amsl_m};
  const double drag = model_->aero().forces(fc).drag_n;
  const double margin = model_->propulsion().maxThrust(airspeed_mps, drive) - drag;
  const double gamma_max = p.gamma_max_deg * std::numbers::pi / 180.0;
  if (margin <= 0.0) return 0.0;
  return std::min(gamma_max, std::asin(std::min(1.0, margin / (p.mass_kg * kGravity_mps2))));
}

double LegPlanner::descentLimit(double airspeed_mps, double altitude_amsl_m) const {
  const VehicleParams& p = model_->params();
  FlightCondition fc{airspeed_mps, 0.0, 0.0, altitude_amsl_m};
  const double drag = model_->aero().forces(fc).drag_n;
  const double gamma_max = p.gamma_max_deg * std::numbers::pi / 180.0;
  // A little inside the glide angle so that thrust stays >= 0 with the smaller lift of a descent.
  return std::min(gamma_max, 0.98 * std::asin(std::min(1.0, drag / (p.mass_kg * kGravity_mps2))));
}

LegPlan LegPlanner::plan(const VehicleState& start, const Waypoint& target) const {
  const VehicleParams& p = model_->params();
  const Aerodynamics& aero = model_->aero();
  LegPlan plan;
  const double vb = target.airspeed_mps;
  const double bank = target.bank_deg * std::numbers::pi / 180.0;
  const double z0 = start.z_m;
  double px = start.x_m, py = start.y_m;
  const double psi = start.heading_rad;

  auto atmosphereAt = [&](double z_m) { return isaAtmosphere(home_alt_m_ + z_m); };
  auto stalls = [&](double v, double bank_rad, double z_m) {
    return v < aero.stallSpeed(atmosphereAt(z_m).density_kgpm3, bank_rad);
  };
  auto tooMuchThrust = [&](double v, double gamma, double bank_rad, double accel, double z_m) {
    const FlightCondition fc{v, gamma, bank_rad, home_alt_m_ + z_m};
    return model_->thrustRequired(fc, accel) > model_->propulsion().maxThrust(v, start.drive) * (1.0 + 1e-9);
  };

  // 1. Level speed change toward the target's airspeed.
  const double v0 = start.airspeed_mps;
  if (std::abs(vb - v0) > 1e-6) {
    FlightSegment s;
    s.kind = SegmentKind::Accelerate;
    s.start_speed_mps = v0;
    s.accel_mps2 = vb > v0 ? p.accel_mps2 : -p.accel_mps2;
    s.duration_s = std::abs(vb - v0) / p.accel_mps2;
    const auto atm = atmosphereAt(z0);
    s.density_kgpm3 = atm.density_kgpm3;
    s.kinematic_viscosity_m2ps = atm.kinematic_viscosity_m2ps;
    if (stalls(std::min(v0, vb), 0.0, z0)) plan.failure = FailureReason::Stall;
    // Speeding up needs the most thrust at the end speed; slowing down, at the start (the most drag).
    if (tooMuchThrust(s.accel_mps2 > 0 ? vb : v0, 0.0, 0.0, s.accel_mps2, z0)) plan.failure = FailureReason::Thrust;
    const double dist = 0.5 * (v0 + vb) * s.duration_s;
    px += dist * std::cos(psi) + wind_.east_mps * s.duration_s;
    py += dist * std::sin(psi) + wind_.north_mps * s.duration_s;
    plan.segments.push_back(s);
  }
  if (stalls(vb, bank, std::max(z0, target.z_m))) plan.failure = FailureReason::Stall;

  // 2. Horizontal geometry and the flight-path angle, iterated because the radius depends on cos(gamma).
  const double dz = target.z_m - z0;
  const double z_mid = 0.5 * (z0 + target.z_m);
  const double climb_lim = climbLimit(vb, bank, home_alt_m_ + z_mid, start.drive);
  const double descent_lim = descentLimit(vb, home_alt_m_ + z_mid);
  if (dz > 0 && climb_lim <= 0.0) plan.failure = FailureReason::Thrust;
  double gamma = 0.0;
  TurnGeometry geom;
  int helix_circles = 0;
  double r = 0.0;
  // The inputs of the last wind geometry (its angle and helix count): the loop's last one often is final.
  double geom_gamma = std::numeric_limits<double>::quiet_NaN();
  int geom_helix = -1;
  const double rate = kGravity_mps2 * std::tan(bank) / vb;
  for (int iter = 0; iter < 6; ++iter) {
    r = Aerodynamics::turnRadius(vb, bank, gamma);
    if (wind_.calm()) {
      const TurnGeometry left = turnToward(px, py, psi, r, +1, target.x_m, target.y_m);
      const TurnGeometry right = turnToward(px, py, psi, r, -1, target.x_m, target.y_m);
      geom = left.horizontal(r) <= right.horizontal(r) ? left : right;
    } else {
      // Helix circles come first and only drift the aircraft: the turn starts where they leave it.
      const double helix_s = helix_circles * kTwoPi / rate;
      geom = windTurnGeometry(px + wind_.east_mps * helix_s, py + wind_.north_mps * helix_s, psi, r, rate,
                              vb * std::cos(gamma), wind_, target.x_m, target.y_m, solver_);
      if (geom.wind_failure) {
        plan.failure = FailureReason::Wind;
        return plan;
      }
      geom_gamma = gamma;
      geom_helix = helix_circles;
    }
    const double horizontal = geom.horizontal(r);
    const double lim = dz >= 0 ? climb_lim : descent_lim;
    helix_circles = 0;
    if (std::abs(dz) > 1e-9 && lim > 0.0) {
      const double needed = std::abs(dz) / std::tan(lim);
      if (needed > horizontal) helix_circles = static_cast<int>(std::ceil((needed - horizontal) / (kTwoPi * r)));
    }
    const double total = horizontal + helix_circles * kTwoPi * r;
    const double next = total > 1e-9 ? std::atan(dz / total) : 0.0;
    if (std::abs(next - gamma) < 1e-12) break;
    gamma = next;
  }
  if (!plan.ok()) return plan;
  const bool same_inputs = gamma == geom_gamma && helix_circles == geom_helix;
  if (!wind_.calm() && !(same_inputs && solver_ == TurnSolver::Newton)) {
    // The drift depends on the helix count the loop settled on: roll out from where those circles end.
    r = Aerodynamics::turnRadius(vb, bank, gamma);
    const double helix_s = helix_circles * kTwoPi / rate;
    geom = windTurnGeometry(px + wind_.east_mps * helix_s, py + wind_.north_mps * helix_s, psi, r, rate,
                            vb * std::cos(gamma), wind_, target.x_m, target.y_m, solver_);
    if (geom.wind_failure) {
      plan.failure = FailureReason::Wind;
      return plan;
    }
  }

  const double v_h = vb * std::cos(gamma);
  auto addSegment = [&](SegmentKind kind, double horizontal_m, int sign, double seg_bank, double z_start) {
    FlightSegment s;
    s.kind = kind;
    s.start_speed_mps = vb;
    s.gamma_rad = gamma;
    s.bank_rad = seg_bank;
    s.turn_sign = sign;
    s.duration_s = horizontal_m / v_h;
    const auto atm = atmosphereAt(z_start + 0.5 * horizontal_m * std::tan(gamma));
    s.density_kgpm3 = atm.density_kgpm3;
    s.kinematic_viscosity_m2ps = atm.kinematic_viscosity_m2ps;
    plan.segments.push_back(s);
    return z_start + horizontal_m * std::tan(gamma);
  };
  double z = z0;
  if (geom.extension_m > 0.0) z = addSegment(SegmentKind::Straight, geom.extension_m, 0, 0.0, z);
  if (helix_circles > 0) z = addSegment(SegmentKind::Helix, helix_circles * kTwoPi * r, geom.sign, bank, z);
  if (geom.turn_rad > 1e-9) z = addSegment(SegmentKind::Turn, geom.turn_rad * r, geom.sign, bank, z);
  addSegment(SegmentKind::Straight, geom.straight_m, 0, 0.0, z);
  plan.segments.back().ends_at_target = true;

  // Every constant segment must be flyable with the present drive, level and descending ones too: after
  // both motors have failed (docs/simulator.md, "Several faults") nothing can hold even level flight.
  for (const FlightSegment& s : plan.segments) {
    if (s.kind == SegmentKind::Accelerate) continue;
    if (tooMuchThrust(vb, gamma, s.bank_rad, 0.0, z_mid)) {
      plan.failure = FailureReason::Thrust;
      return plan;
    }
  }
  for (const FlightSegment& s : plan.segments) plan.duration_s += s.duration_s;
  return plan;
}

}  // namespace pdm
