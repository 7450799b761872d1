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

namespace {

// One leg cut into segments, step by step: the state the steps share (the position after the speed change,
// the angle and helix count the iteration settles on, the plan so far) lives here, not in one long function.
// Built and used by one LegPlanner::plan call; borrows the planner's model.
class LegBuilder {
 public:
  LegBuilder(const LegPlanner& planner, const VehicleModel& model, double home_alt_m, const WindVector& wind,
             TurnSolver solver, const VehicleState& start, const Waypoint& target)
      : planner_(planner),
        model_(model),
        home_alt_m_(home_alt_m),
        wind_(wind),
        solver_(solver),
        start_(start),
        target_(target),
        vb_(target.airspeed_mps),
        bank_(target.bank_deg * std::numbers::pi / 180.0),
        z0_(start.z_m),
        px_(start.x_m),
        py_(start.y_m),
        psi_(start.heading_rad) {}

  LegPlan build();

 private:
  [[nodiscard]] AtmosphereSample atmosphereAt(double z_m) const { return isaAtmosphere(home_alt_m_ + z_m); }
  [[nodiscard]] bool stalls(double v, double bank_rad, double z_m) const {
    return v < model_.aero().stallSpeed(atmosphereAt(z_m).density_kgpm3, bank_rad);
  }
  [[nodiscard]] bool tooMuchThrust(double v, double gamma, double bank_rad, double accel, double z_m) const {
    const FlightCondition fc{v, gamma, bank_rad, home_alt_m_ + z_m};
    return model_.thrustRequired(fc, accel) > model_.propulsion().maxThrust(v, start_.drive) * (1.0 + 1e-9);
  }
  void changeSpeed();
  bool settleFlightPathAngle();
  bool rollOutAfterSettledHelix();
  [[nodiscard]] TurnGeometry windGeometry() const;
  double addSegment(SegmentKind kind, double horizontal_m, int sign, double seg_bank, double z_start);
  void addConstantSegments();
  [[nodiscard]] bool constantSegmentsFlyable() const;

  const LegPlanner& planner_;
  const VehicleModel& model_;
  double home_alt_m_;
  const WindVector& wind_;
  TurnSolver solver_;
  const VehicleState& start_;
  const Waypoint& target_;
  const double vb_;
  const double bank_;
  const double z0_;
  double px_, py_;
  const double psi_;
  LegPlan plan_;
  double z_mid_ = 0.0;
  double gamma_ = 0.0;
  TurnGeometry geom_;
  bool same_inputs_ = false;  // the loop's last wind geometry had the settled angle and helix count
  int helix_circles_ = 0;
  double r_ = 0.0;
  double rate_ = 0.0;
};

LegPlan LegBuilder::build() {
  changeSpeed();
  if (stalls(vb_, bank_, std::max(z0_, target_.z_m))) plan_.failure = FailureReason::Stall;
  if (!settleFlightPathAngle()) return plan_;
  if (!plan_.ok()) return plan_;
  if (!rollOutAfterSettledHelix()) return plan_;
  addConstantSegments();
  if (!constantSegmentsFlyable()) {
    plan_.failure = FailureReason::Thrust;
    return plan_;
  }
  for (const FlightSegment& s : plan_.segments) plan_.duration_s += s.duration_s;
  return plan_;
}

// 1. Level speed change toward the target's airspeed; it moves the point the turn starts from.
void LegBuilder::changeSpeed() {
  const VehicleParams& p = model_.params();
  const double v0 = start_.airspeed_mps;
  if (!(std::abs(vb_ - v0) > 1e-6)) return;
  FlightSegment s;
  s.kind = SegmentKind::Accelerate;
  s.start_speed_mps = v0;
  s.accel_mps2 = vb_ > v0 ? p.accel_mps2 : -p.accel_mps2;
  s.duration_s = std::abs(vb_ - v0) / p.accel_mps2;
  const auto atm = atmosphereAt(z0_);
  s.density_kgpm3 = atm.density_kgpm3;
  s.kinematic_viscosity_m2ps = atm.kinematic_viscosity_m2ps;
  if (stalls(std::min(v0, vb_), 0.0, z0_)) plan_.failure = FailureReason::Stall;
  // Speeding up needs the most thrust at the end speed; slowing down, at the start (the most drag).
  if (tooMuchThrust(s.accel_mps2 > 0 ? vb_ : v0, 0.0, 0.0, s.accel_mps2, z0_))
    plan_.failure = FailureReason::Thrust;
  const double dist = 0.5 * (v0 + vb_) * s.duration_s;
  px_ += dist * std::cos(psi_) + wind_.east_mps * s.duration_s;
  py_ += dist * std::sin(psi_) + wind_.north_mps * s.duration_s;
  plan_.segments.push_back(s);
}

// The roll-out in wind for the present radius, angle and helix count: helix circles come first and only
// drift the aircraft, so the turn starts where they leave it.
TurnGeometry LegBuilder::windGeometry() const {
  const double helix_s = helix_circles_ * kTwoPi / rate_;
  return windTurnGeometry(px_ + wind_.east_mps * helix_s, py_ + wind_.north_mps * helix_s, psi_, r_, rate_,
                          vb_ * std::cos(gamma_), wind_, target_.x_m, target_.y_m, solver_);
}

// 2. Horizontal geometry and the flight-path angle, iterated because the radius depends on cos(gamma).
// False when no roll-out exists in the wind (plan_.failure says so).
bool LegBuilder::settleFlightPathAngle() {
  const double dz = target_.z_m - z0_;
  z_mid_ = 0.5 * (z0_ + target_.z_m);
  const double climb_lim = planner_.climbLimit(vb_, bank_, home_alt_m_ + z_mid_, start_.drive);
  const double descent_lim = planner_.descentLimit(vb_, home_alt_m_ + z_mid_);
  if (dz > 0 && climb_lim <= 0.0) plan_.failure = FailureReason::Thrust;
  // The inputs of the last wind geometry (its angle and helix count): the loop's last one often is final.
  double geom_gamma = std::numeric_limits<double>::quiet_NaN();
  int geom_helix = -1;
  rate_ = kGravity_mps2 * std::tan(bank_) / vb_;
  for (int iter = 0; iter < 6; ++iter) {
    r_ = Aerodynamics::turnRadius(vb_, bank_, gamma_);
    if (wind_.calm()) {
      const TurnGeometry left = turnToward(px_, py_, psi_, r_, +1, target_.x_m, target_.y_m);
      const TurnGeometry right = turnToward(px_, py_, psi_, r_, -1, target_.x_m, target_.y_m);
      geom_ = left.horizontal(r_) <= right.horizontal(r_) ? left : right;
    } else {
      geom_ = windGeometry();
      if (geom_.wind_failure) {
        plan_.failure = FailureReason::Wind;
        return false;
      }
      geom_gamma = gamma_;
      geom_helix = helix_circles_;
    }
    const double horizontal = geom_.horizontal(r_);
    const double lim = dz >= 0 ? climb_lim : descent_lim;
    helix_circles_ = 0;
    if (std::abs(dz) > 1e-9 && lim > 0.0) {
      const double needed = std::abs(dz) / std::tan(lim);
      if (needed > horizontal)
        helix_circles_ = static_cast<int>(std::ceil((needed - horizontal) / (kTwoPi * r_)));
    }
    const double total = horizontal + helix_circles_ * kTwoPi * r_;
    const double next = total > 1e-9 ? std::atan(dz / total) : 0.0;
    if (std::abs(next - gamma_) < 1e-12) break;
    gamma_ = next;
  }
  same_inputs_ = gamma_ == geom_gamma && helix_circles_ == geom_helix;
  return true;
}

// The drift depends on the helix count the loop settled on: roll out from where those circles end (unless
// the loop's last wind geometry already had these inputs and Newton, which is exact, found it).
bool LegBuilder::rollOutAfterSettledHelix() {
  if (wind_.calm() || (same_inputs_ && solver_ == TurnSolver::Newton)) return true;
  r_ = Aerodynamics::turnRadius(vb_, bank_, gamma_);
  geom_ = windGeometry();
  if (geom_.wind_failure) {
    plan_.failure = FailureReason::Wind;
    return false;
  }
  return true;
}

// One constant segment of the leg at the settled angle; returns the height it ends at.
double LegBuilder::addSegment(SegmentKind kind, double horizontal_m, int sign, double seg_bank,
                              double z_start) {
  const double v_h = vb_ * std::cos(gamma_);
  FlightSegment s;
  s.kind = kind;
  s.start_speed_mps = vb_;
  s.gamma_rad = gamma_;
  s.bank_rad = seg_bank;
  s.turn_sign = sign;
  s.duration_s = horizontal_m / v_h;
  const auto atm = atmosphereAt(z_start + 0.5 * horizontal_m * std::tan(gamma_));
  s.density_kgpm3 = atm.density_kgpm3;
  s.kinematic_viscosity_m2ps = atm.kinematic_viscosity_m2ps;
  plan_.segments.push_back(s);
  return z_start + horizontal_m * std::tan(gamma_);
}

// 3. Extension, helix circles, turn and the final straight, in the order they are flown.
void LegBuilder::addConstantSegments() {
  double z = z0_;
  if (geom_.extension_m > 0.0) z = addSegment(SegmentKind::Straight, geom_.extension_m, 0, 0.0, z);
  if (helix_circles_ > 0)
    z = addSegment(SegmentKind::Helix, helix_circles_ * kTwoPi * r_, geom_.sign, bank_, z);
  if (geom_.turn_rad > 1e-9) z = addSegment(SegmentKind::Turn, geom_.turn_rad * r_, geom_.sign, bank_, z);
  addSegment(SegmentKind::Straight, geom_.straight_m, 0, 0.0, z);
  plan_.segments.back().ends_at_target = true;
}

// Every constant segment must be flyable with the present drive, level and descending ones too: after
// both motors have failed (docs/simulator.md, "Several faults") nothing can hold even level flight.
bool LegBuilder::constantSegmentsFlyable() const {
  for (const FlightSegment& s : plan_.segments) {
    if (s.kind == SegmentKind::Accelerate) continue;
    if (tooMuchThrust(vb_, gamma_, s.bank_rad, 0.0, z_mid_)) return false;
  }
  return true;
}

}  // namespace

LegPlan LegPlanner::plan(const VehicleState& start, const Waypoint& target) const {
  LegBuilder builder(*this, *model_, home_alt_m_, wind_, solver_, start, target);
  return builder.build();
}

}  // namespace pdm
