// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/leg_cost_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "model/atmosphere.h"
#include "planning/battery_energy_budget.h"
#include "sim/detour_planner.h"
#include "sim/last_straight.h"
#include "sim/segment_kinematics.h"
#include "sim/segment_power.h"

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Where the simulator ends a leg is found by root-finding and the next leg starts there: allow a metre.
constexpr double kPositionSlack_m = 1.0;
// The re-aimed last straight can differ from the planned flight-path angle by rounding only; a wide margin.
constexpr double kGammaMargin_rad = 5.0 * std::numbers::pi / 180.0;
// Margin on the bounds that replicate the simulator's own segments: covers the integrator's error.
constexpr double kRelativeMargin = 1e-3;
constexpr double kAbsoluteMargin_j = 1.0;
// Speed changes are bounded in this many bands of speed.
constexpr int kSpeedBands = 8;
// How far ahead the largest gust is taken for the bounds: far longer than the vehicle can fly.
constexpr std::size_t kGustHorizonCells = 7200;

double degToRad(double d) {
  return d * std::numbers::pi / 180.0;
}

// Exact minimum of the clamped bilinear table over an axis-aligned rectangle: on every cell the minimum of a
// bilinear function lies at a corner, so the rectangle's corners and the grid lines inside it suffice.
double profileDragMin(const ProfileDragTable& t, double a_lo_rad, double a_hi_rad, double re_lo,
                      double re_hi) {
  if (t.empty()) return 0.0;
  // The rectangle's ends and the axis values inside it, visited without building a list (this runs for
  // every speed band of every first leg of every node bound).
  auto points = [](const std::vector<double>& axis, double lo, double hi, auto&& visit) {
    visit(lo);
    visit(hi);
    for (double a : axis)
      if (a > lo && a < hi) visit(a);
  };
  const double to_deg = 180.0 / std::numbers::pi;
  double best = kInf;
  points(t.alphaDeg(), a_lo_rad * to_deg, a_hi_rad * to_deg, [&](double a_deg) {
    points(t.reynolds(), re_lo, re_hi, [&](double re) { best = std::min(best, t.cd(a_deg / to_deg, re)); });
  });
  return best;
}

}  // namespace

LegCostBound::LegCostBound(const ReplanningProblem& problem, Options options)
    : problem_(&problem),
      planner_(*problem.model, problem.sim_options.home_alt_amsl_m, problem.sim_options.wind,
               problem.sim_options.turn_solver) {
  gusts_ = problem.disturbance && problem.disturbance->hasGusts();
  wind_max_mps_ =
      problem.sim_options.wind.speed() + (gusts_ ? problem.disturbance->maxGust(kGustHorizonCells) : 0.0);
  const VehicleParams& p = problem.model->params();
  // The drive can still change at a later fault: take the most favourable of the present one and those.
  std::vector<DriveConfig> drives{problem.start.drive};
  for (const TimedFault& f : problem.timed_faults)
    if (f.onset_s > problem.start.t_s) drives.push_back(driveAt(problem.timed_faults, p, f.onset_s));
  eta_m_ = 0.0;
  double share1 = kInf, share2 = kInf;
  for (const DriveConfig& d : drives) {
    eta_m_ = std::max(eta_m_, d.efficiency);
    share1 = std::min(share1, d.motor1_share);
    share2 = std::min(share2, d.motor2_share);
  }
  motor_ = share2 > share1 ? 2 : 1;
  share_ = std::max(share1, share2);
  both_motors_ = share1 == share2;
  const MotorThermal& th = problem.model->motorThermal();
  // The most the airflow can cool (admissible): h at the fastest airspeed the aircraft can fly here, i.e.
  // the fastest waypoint (legs accelerate between waypoint speeds) or the present speed.
  double v_max = std::max({problem.start.airspeed_mps, p.cruise_speed_mps, p.default_airspeed_mps});
  for (const Waypoint& w : problem.scenario.waypoints) v_max = std::max(v_max, w.airspeed_mps);
  cooling_w_ = th.transferAt(v_max) * (p.motor_temp_limit_c + kCelsiusToKelvin - th.ambient_k);
  gamma_cap_rad_ = std::min(0.5 * std::numbers::pi - 1e-3, degToRad(p.gamma_max_deg) + kGammaMargin_rad);
  // Gusts move the aircraft up and down: its altitude is then not monotone over a leg.
  spread_climb_ = options.spread_climb && !gusts_;
  if (options.pack_losses) setUpPackLosses();
}

void LegCostBound::setUpPackLosses() {
  // Gusts move the aircraft off the constant-speed stretches the bound rests on; a rally point's landing
  // target has legs no profile prices.
  if (gusts_ || problem_->terminals.size() != 1 || problem_->terminals.front() != problem_->home_id) return;
  const VehicleParams& p = problem_->model->params();
  const BatteryEnergyBudget battery(problem_->model->battery(), problem_->start.battery.q_b);
  const double v_max = battery.maxVoltage(problem_->start.battery.q_b);
  if (!(v_max > 0.0) || !std::isfinite(v_max)) return;
  const std::vector<Waypoint>& places = problem_->places;
  if (places.empty()) return;
  double z_lo = kInf, z_hi = -kInf, bank = 0.0;
  for (const Waypoint& w : places) {
    z_lo = std::min(z_lo, w.z_m);
    z_hi = std::max(z_hi, w.z_m);
    bank = std::max(bank, degToRad(w.bank_deg));
  }
  // Every stretch flies at a place's airspeed, between altitudes of places, banked at most as the most
  // banked place: its drag bound is at least the one over all of them, so its level current is at least
  // the least of these.
  double least = kInf, sum = 0.0, k_max = 0.0;
  std::vector<double> efficiencies;
  for (const Waypoint& w : places) {
    const double v = w.airspeed_mps;
    const double eta = problem_->model->propulsion().propellerEfficiency(v) * eta_m_ * p.eta_t;
    if (!(eta > 0.0) || !(v > 0.0)) return;
    const double drag =
        dragLowerBound(v, v, z_lo - kPositionSlack_m, z_hi + kPositionSlack_m, bank, gamma_cap_rad_);
    const double current = drag * v / (eta * v_max);
    least = std::min(least, current);
    sum += current;
    efficiencies.push_back(eta);
  }
  // Any a up to twice the least level current keeps every stretch's term growing with its length; the
  // route's mean current is the best a (it maximises 2 a Q - a^2 T), and the places' mean level current is
  // what is known of it before a route is chosen.
  const double a = std::min(2.0 * least, sum / static_cast<double>(places.size()));
  for (double eta : efficiencies)
    k_max = std::max(k_max, 2.0 * a * p.mass_kg * kGravity_mps2 / (eta * v_max));
  pack_.emplace(*problem_, a, v_max, k_max, z_hi, kPositionSlack_m);
  // A route's sum holds, a leg's bound need not be >= 0 (a speed change at almost no power); where one is
  // not, the graphs that clamp costs at 0 would lose the sum: count no losses at all.
  for (const Waypoint& to : places) {
    const LegCost first = fromState(problem_->start, to, v_max);
    if (first.flyable && !(first.energy_j >= 0.0)) {
      pack_.reset();
      return;
    }
    for (const Waypoint& from : places) {
      if (from.id == to.id) continue;
      const LegCost c = cost(profileBetween(from, to), v_max);
      if (c.flyable && !(c.energy_j >= 0.0)) {
        pack_.reset();
        return;
      }
    }
  }
}

LegCost LegCostBound::fromState(const VehicleState& start, const Waypoint& to, double max_voltage_v) const {
  LegCost c = cost(profileFromState(start, to), max_voltage_v);
  if (pack_ && c.flyable) c.energy_j += (1.0 - kRelativeMargin) * pack_->firstLeg(to.z_m);
  return c;
}

double LegCostBound::packLossAllowance(const VehicleState& start) const {
  // Enlarged by the margins, as the legs' bounds are shrunk by them.
  return pack_ ? (1.0 + kRelativeMargin) * pack_->allowance(start) + kAbsoluteMargin_j : 0.0;
}

double LegCostBound::airPathOver(double ground_m, double airspeed_mps) const {
  if (wind_max_mps_ <= 0.0) return ground_m;
  return ground_m * airspeed_mps / (airspeed_mps + wind_max_mps_);
}

double LegCostBound::airPathAlong(double ground_m, double airspeed_mps, double ux, double uy,
                                  double spread_rad) const {
  const WindVector& w = problem_->sim_options.wind;
  const double speed = w.speed();
  if (gusts_ || speed <= 0.0) return airPathOver(ground_m, airspeed_mps);
  const double phi = std::acos(std::clamp((w.east_mps * ux + w.north_mps * uy) / speed, -1.0, 1.0));
  const double along = airspeed_mps + speed * std::cos(std::max(0.0, phi - spread_rad));
  if (!(along > 0.0)) return airPathOver(ground_m, airspeed_mps);
  // Never above the speed-only bound (rounding): the along-track speed is at most v + |w|.
  return std::max(airPathOver(ground_m, airspeed_mps), ground_m * airspeed_mps / along);
}

double LegCostBound::heatCapacity(const VehicleState& s) const {
  const VehicleParams& p = problem_->model->params();
  const double limit_k = p.motor_temp_limit_c + kCelsiusToKelvin;
  // With equal shares the heat bounds hold for either motor, so the hotter one gives the tighter budget;
  // otherwise only for the monitored one.
  double temp_k = motor_ == 1 ? s.motor1_temp_k : s.motor2_temp_k;
  if (both_motors_) temp_k = std::max(s.motor1_temp_k, s.motor2_temp_k);
  return problem_->model->motorThermal().thermal_inertia_j_per_k * (limit_k - temp_k);
}

double LegCostBound::dragLowerBound(double v_lo, double v_hi, double z_lo_m, double z_hi_m, double bank_rad,
                                    double gamma_cap_rad, double min_bank_rad) const {
  const double home = problem_->sim_options.home_alt_amsl_m;
  const AtmosphereSample a = isaAtmosphere(home + z_lo_m);
  const AtmosphereSample b = z_hi_m == z_lo_m ? a : isaAtmosphere(home + z_hi_m);
  return dragBetween(a, b, v_lo, v_hi, bank_rad, gamma_cap_rad, min_bank_rad);
}

double LegCostBound::dragBetween(const AtmosphereSample& a, const AtmosphereSample& b, double v_lo,
                                 double v_hi, double bank_rad, double gamma_cap_rad,
                                 double min_bank_rad) const {
  const VehicleParams& p = problem_->model->params();
  const double rho_min = std::min(a.density_kgpm3, b.density_kgpm3);
  const double rho_max = std::max(a.density_kgpm3, b.density_kgpm3);
  const double nu_min = std::min(a.kinematic_viscosity_m2ps, b.kinematic_viscosity_m2ps);
  const double nu_max = std::max(a.kinematic_viscosity_m2ps, b.kinematic_viscosity_m2ps);
  const double weight = p.mass_kg * kGravity_mps2;
  const double lift_lo =
      weight * std::cos(gamma_cap_rad) / std::cos(min_bank_rad);  // L = m g cos(gamma) / cos(phi)
  const double lift_hi = weight / std::cos(bank_rad);
  const double s = p.wing_area_m2;
  const double chord = p.wing_area_m2 / p.wing_span_m;
  const double two_pi = 2.0 * std::numbers::pi;
  const double alpha_lo = lift_lo / (0.5 * rho_max * v_hi * v_hi * s * two_pi);
  const double alpha_hi = lift_hi / (0.5 * rho_min * v_lo * v_lo * s * two_pi);
  const double cdp =
      profileDragMin(p.profile_drag, alpha_lo, alpha_hi, v_lo * chord / nu_max, v_hi * chord / nu_min);
  // D = q S (C_Dp + dC_D0) + L^2 / (q S pi e AR): each term at its own least favourable density and lift.
  const double parasite = 0.5 * rho_min * s * (cdp + p.airframe_cd0);
  const double induced = inducedDragTimesV2(lift_lo, rho_max);
  const double v_star = std::clamp(std::pow(induced / parasite, 0.25), v_lo, v_hi);
  return parasite * v_star * v_star + induced / (v_star * v_star);
}

double LegCostBound::inducedDragTimesV2(double lift_n, double rho_kgpm3) const {
  const VehicleParams& p = problem_->model->params();
  return lift_n * lift_n /
         (0.5 * rho_kgpm3 * p.wing_area_m2 * std::numbers::pi * p.span_efficiency * p.aspectRatio());
}

double LegCostBound::levelInducedDrag(double v, double z_lo_m) const {
  // The densest air of the stretch is at its lowest point (kept at or below z_lo_m by the caller's slack).
  const double rho_max = isaAtmosphere(problem_->sim_options.home_alt_amsl_m + z_lo_m).density_kgpm3;
  return inducedDragTimesV2(problem_->model->params().mass_kg * kGravity_mps2, rho_max) / (v * v);
}

void LegCostBound::addSpeedChange(double v0, double v1, double z_lo_m, double z_hi_m,
                                  LegProfile& profile) const {
  const VehicleParams& p = problem_->model->params();
  if (std::abs(v1 - v0) <= 1e-6) return;
  const double accel = v1 > v0 ? p.accel_mps2 : -p.accel_mps2;
  const double home = problem_->sim_options.home_alt_amsl_m;
  const AtmosphereSample atm_lo = isaAtmosphere(home + z_lo_m);
  const AtmosphereSample atm_hi = z_hi_m == z_lo_m ? atm_lo : isaAtmosphere(home + z_hi_m);
  // Cut into speed bands: drag and propeller efficiency change with speed, and one band for the whole change
  // would take the drag at its least and the efficiency at its best over all of it.
  for (int k = 0; k < kSpeedBands; ++k) {
    const double a = v0 + (v1 - v0) * k / kSpeedBands, b = v0 + (v1 - v0) * (k + 1) / kSpeedBands;
    const double v_lo = std::min(a, b), v_hi = std::max(a, b);
    const double t = (v_hi - v_lo) / p.accel_mps2;
    const double dist = 0.5 * (a + b) * t;
    const double drag = dragBetween(atm_lo, atm_hi, v_lo, v_hi, 0.0, 0.0, 0.0);
    const double eta_p =
        problem_->model->propulsion().propellerEfficiency(std::clamp(p.cruise_speed_mps, v_lo, v_hi));
    if (!(eta_p > 0.0)) {
      profile.powers.push_back({t, 0.0});
      continue;
    }
    const double eta = eta_p * eta_m_ * p.eta_t;
    // int T v dt >= int (D + m a) v dt = int D ds + m (b^2 - a^2) / 2, and T >= 0.
    profile.energy_j += std::max(0.0, drag * dist + 0.5 * p.mass_kg * (b * b - a * a)) / eta;
    profile.powers.push_back({t, std::max(0.0, drag + p.mass_kg * accel) * v_lo / eta});
  }
}

void LegCostBound::addStretch(const LegProfile::Stretch& s, LegProfile& profile, double extra_work_j) const {
  const VehicleParams& p = problem_->model->params();
  const double eta_p = problem_->model->propulsion().propellerEfficiency(s.speed_mps);
  LegProfile::Stretch st = s;
  st.length_lb_m = std::max(0.0, s.length_lb_m);
  st.efficiency = eta_p * eta_m_ * p.eta_t;
  if (eta_p > 0.0)
    profile.energy_j +=
        std::max(0.0, st.drag_lb_n * st.length_lb_m + extra_work_j + p.mass_kg * kGravity_mps2 * st.climb_m) /
        st.efficiency;
  profile.stretches.push_back(st);
}

LegCost LegCostBound::cost(const LegProfile& profile, double max_voltage_v) const {
  LegCost c;
  c.flyable = profile.flyable;
  if (!profile.flyable) {
    c.energy_j = c.heat_j = kInf;
    return c;
  }
  const VehicleParams& p = problem_->model->params();
  const double r_share2 = problem_->model->motorThermal().resistance_ohm * share_ * share_;
  const double per_power2 = r_share2 / (max_voltage_v * max_voltage_v);  // R s^2 / V_max^2, I = P / V
  double heat = 0.0;
  for (const LegProfile::Power& w : profile.powers)
    heat += w.duration_s * (per_power2 * w.power_lb_w * w.power_lb_w - cooling_w_);
  for (const LegProfile::Stretch& s : profile.stretches) {
    if (!(s.efficiency > 0.0)) {
      heat = -kInf;
      break;
    }
    // I >= (D + m g sin(gamma))^+ v / (eta V_max) pointwise; the integrand is convex in sin(gamma), so by
    // Jensen a constant angle over the stretch is the least, and its length L is then optimised in closed
    // form: g(L) = (A (D L + m g dz)^+^2 / L - c L) / v is convex with its minimum at
    // L* = m g |dz| sqrt(A / (A D^2 - c)). Without A D^2 > c (level flight could cool) no finite bound.
    const double k = s.speed_mps / (s.efficiency * max_voltage_v);
    const double a = r_share2 * k * k;
    const double ad2 = a * s.drag_lb_n * s.drag_lb_n;
    if (!(ad2 > cooling_w_)) {
      heat = -kInf;
      break;
    }
    const double lift_work = p.mass_kg * kGravity_mps2 * s.climb_m;
    const double l = std::max(s.length_lb_m, std::abs(lift_work) * std::sqrt(a / (ad2 - cooling_w_)));
    if (!(l > 0.0)) continue;
    const double y = std::max(0.0, s.drag_lb_n * l + lift_work);
    heat += (a * y * y / l - cooling_w_ * l) / s.speed_mps;
  }
  // Margins for the integrator's error on the quantities these bounds are compared with.
  c.energy_j = std::max(0.0, profile.energy_j * (1.0 - kRelativeMargin) - kAbsoluteMargin_j);
  if (pack_) {
    double loss = 0.0;
    for (const LegProfile::Power& w : profile.powers) loss += pack_->power(w.duration_s, w.power_lb_w);
    for (const LegProfile::Stretch& s : profile.stretches)
      if (s.efficiency > 0.0)
        loss += pack_->stretch(s.speed_mps, s.drag_lb_n, s.length_lb_m, s.climb_max_m, s.efficiency);
    c.energy_j += loss * (loss >= 0.0 ? 1.0 - kRelativeMargin : 1.0 + kRelativeMargin);
  }
  c.heat_j = heat - kRelativeMargin * std::abs(heat) - kAbsoluteMargin_j;
  return c;
}

LegProfile LegCostBound::profileBetween(const Waypoint& from, const Waypoint& to, const LegShape& shape,
                                        bool along_wind) const {
  const VehicleParams& p = problem_->model->params();
  LegProfile profile;
  const double v0 = from.airspeed_mps, v1 = to.airspeed_mps;
  addSpeedChange(v0, v1, from.z_m - kPositionSlack_m, from.z_m + kPositionSlack_m, profile);
  // The speed change is flown level along an unknown heading: the rest of the leg is at least the direct
  // distance less the speed change's length.
  const double accel_s = std::abs(v1 - v0) > 1e-6 ? std::abs(v1 - v0) / p.accel_mps2 : 0.0;
  // The speed change covers its air distance plus what the wind carries it meanwhile.
  const double accel_dist =
      (std::abs(v1 - v0) > 1e-6 ? 0.5 * (v0 + v1) * std::abs(v1 - v0) / p.accel_mps2 : 0.0) +
      (wind_max_mps_ > 0.0 ? wind_max_mps_ * accel_s : 0.0);
  // The shape is calm-air geometry (planning/heading_leg_bound.h): in wind only the end points are known.
  const bool calm_air = calm();
  const double horizontal =
      std::max({0.0, std::hypot(to.x_m - from.x_m, to.y_m - from.y_m) - accel_dist - kPositionSlack_m,
                calm_air ? shape.horizontal_lb_m : 0.0});
  const double vertical = std::max(0.0, std::abs(to.z_m - from.z_m) - kPositionSlack_m);
  // In calm air the path is at least the straight line; in wind, the air path over the ground distance or
  // the climb, whichever is longer (both are lower bounds on it).
  double air = calm_air ? horizontal : airPathOver(horizontal, v1);
  const double direct = std::hypot(to.x_m - from.x_m, to.y_m - from.y_m);
  const double reach = accel_dist + 2.0 * kPositionSlack_m;  // how far the stretch's ends are from A and B
  if (!calm_air && along_wind && direct > 1.01 * reach && horizontal > 0.0) {
    // The stretch's ground displacement is the direct one moved by at most `reach`: within this angle of it.
    const double spread = std::asin(reach / direct) * (1.0 + 1e-6) + 1e-9;
    air = airPathAlong(horizontal, v1, (to.x_m - from.x_m) / direct, (to.y_m - from.y_m) / direct, spread);
  }
  const double path = calm_air ? std::hypot(horizontal, vertical) : std::max(air, vertical);
  const double gamma_cap = calm_air ? std::min(gamma_cap_rad_, shape.gamma_max_rad) : gamma_cap_rad_;
  const double z_lo = std::min(from.z_m, to.z_m) - kPositionSlack_m;
  const double z_hi = std::max(from.z_m, to.z_m) + kPositionSlack_m;
  const double bank = degToRad(to.bank_deg);
  const double drag = dragLowerBound(v1, v1, z_lo, z_hi, bank, gamma_cap);
  // Banked flight needs more lift, so more induced drag, than the level bound above assumes.
  double extra_work = 0.0;
  if (calm_air && shape.banked_lb_m > 0.0)
    extra_work =
        std::max(0.0, dragLowerBound(v1, v1, z_lo, z_hi, bank, gamma_cap, bank) - drag) * shape.banked_lb_m;
  // The drag bound takes the lift of the steepest angle over the whole stretch, but a leg climbs or descends
  // only |dz|: the leg planner spreads it at one flight-path angle over the stretch (sim/leg_planner.h), so
  // its altitude is monotone and int |sin(gamma)| ds = |dz| (the ends each within the position slack). The
  // induced drag is at least I cos^2(gamma), I the level one in the densest air, and
  // cos^2 = 1 - sin^2 >= 1 - sin(cap) |sin(gamma)| where |gamma| <= cap, so over a stretch of length L it
  // does at least I (L - sin(cap) |dz|) of work: I sin(cap) (sin(cap) L - |dz|) more than the bound's
  // I cos^2(cap) L (increasing in L, so L's lower bound serves).
  if (spread_climb_) {
    const double sin_cap = std::sin(gamma_cap);
    const double climb = std::abs(to.z_m - from.z_m) + 2.0 * kPositionSlack_m;
    extra_work += levelInducedDrag(v1, z_lo) * sin_cap * std::max(0.0, sin_cap * path - climb);
  }
  addStretch(
      {v1, drag, path, to.z_m - from.z_m - kPositionSlack_m, 0.0, to.z_m - from.z_m + 2.0 * kPositionSlack_m},
      profile, extra_work);
  return profile;
}

bool LegCostBound::addPlan(const VehicleState& start, const LegPlan& plan, const Waypoint& to,
                           LegProfile& profile) const {
  // The most favourable drive (the same as the simulator's unless a fault is still to come).
  DriveConfig drive = start.drive;
  drive.efficiency = eta_m_;
  // Constant-power segments, flown exactly as planned: their energy is the power times the duration.
  auto addExact = [&](const FlightSegment& seg) {
    const double power = segmentPower(*problem_->model, seg, seg.start_speed_mps, drive);
    profile.energy_j += power * seg.duration_s;
    profile.powers.push_back({seg.duration_s, power});
  };
  Kinematics k = start.kinematics();
  for (const FlightSegment& seg : plan.segments) {
    if (seg.kind == SegmentKind::Accelerate) {
      addSpeedChange(seg.start_speed_mps, seg.start_speed_mps + seg.accel_mps2 * seg.duration_s, k.z_m, k.z_m,
                     profile);
    } else if (seg.ends_at_target) {
      // Re-aimed from where the turn really ended (the same closed-form kinematics as the simulator's).
      const AimedStraight last = aimLastStraight(seg, k, to, problem_->sim_options.wind);
      if (last.wind_failure) return false;
      if (last.aimed()) addExact(last.segment);
    } else {
      addExact(seg);
    }
    const WindVector& w = problem_->sim_options.wind;
    k = kinematicsAfter(seg, k, seg.duration_s);
    k.x_m += w.east_mps * seg.duration_s;  // the steady wind carries the aircraft (0 in calm air)
    k.y_m += w.north_mps * seg.duration_s;
  }
  return true;
}

LegProfile LegCostBound::profileFromPoint(const VehicleState& start, const Waypoint& to) const {
  Waypoint here;
  here.x_m = start.x_m;
  here.y_m = start.y_m;
  here.z_m = start.z_m;
  here.airspeed_mps = start.airspeed_mps;
  return profileBetween(here, to, {}, true);
}

LegProfile LegCostBound::profileFromState(const VehicleState& start, const Waypoint& to) const {
  if (gusts_) {
    // Gusts move the aircraft off the planned segments: bound the leg as from a waypoint at this state.
    if (!planner_.plan(start, to).ok()) {
      LegProfile refused;
      refused.flyable = false;
      return refused;
    }
    return profileFromPoint(start, to);
  }
  // Where the fence is in force, the leg is the chain of legs through the simulator's own detour points
  // (sim/detour_planner.h: the same points from the same state).
  LegProfile profile;
  std::vector<Waypoint> targets;
  const SimulatorOptions& o = problem_->sim_options;
  if (o.fence && !o.fence->empty() && start.t_s >= o.fence_from_s - 1e-9) {
    const DetourPlanner detours(planner_, *o.fence, o.wind);
    const DetourPlan d = detours.plan(start, to);
    if (!d.ok()) {
      profile.flyable = false;
      return profile;
    }
    targets = d.vias;
  }
  targets.push_back(to);
  VehicleState s = start;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const LegPlan plan = planner_.plan(s, targets[i]);
    if (!plan.ok() || !addPlan(s, plan, targets[i], profile)) {
      profile.flyable = false;
      return profile;
    }
    if (i + 1 < targets.size()) s = DetourPlanner(planner_, *o.fence, o.wind).trace(s, plan, targets[i]).end;
  }
  return profile;
}

}  // namespace pdm
