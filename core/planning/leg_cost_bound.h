// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Admissible lower bounds on what one leg costs (docs/planning.md section 5): the electrical energy drawn
// from the pack, and the thermal weight int (R I_m^2 - h (T_fail - T_a)) dt of the monitored motor. Built
// from the power equation at the most favourable drive, drag, propeller efficiency and voltage the leg can
// see, never from a fitted guess. In wind the air path may be shorter than the ground path (a tailwind):
// lengths are divided by (v + w_max) / v, w_max the mean wind plus the largest gust of the sample's path
// within the first two hours (bounds stay admissible for flights shorter than that). Borrows the problem
// (which must outlive it); immutable, thread-safe.
#include <optional>
#include <vector>

#include "mission/replanning_problem.h"
#include "model/atmosphere.h"
#include "planning/pack_loss_bound.h"
#include "sim/leg_planner.h"

namespace pdm {

struct LegCost {
  double energy_j = 0.0;  // <= electrical energy the leg draws from the pack
  double heat_j = 0.0;    // <= thermal weight of the leg; -infinity when no finite bound exists
  bool flyable =
      true;  // false: the leg planner refuses the leg (stall, thrust) exactly as the simulator does
};

// What is known of a leg's path beyond its end points (planning/heading_leg_bound.h): its constant-speed
// part is at least so long, at least so much of it is flown banked at the target's bank (the turn and any
// helix circles), and its flight-path angle is at most so steep. The defaults know nothing more.
struct LegShape {
  double horizontal_lb_m = 0.0;  // horizontal length flown at the target's airspeed (after the speed change)
  double banked_lb_m = 0.0;      // horizontal length of it flown banked
  double gamma_max_rad = 10.0;   // |flight-path angle| there (10: no better cap than the vehicle's)
};

// The pieces of a leg bound that do not depend on the voltage bound, so that one profile serves every band.
struct LegProfile {
  struct Power {  // a stretch of known duration whose electrical power is at least power_lb_w
    double duration_s, power_lb_w;
  };
  struct Stretch {  // a constant-speed stretch of unknown shape: length >= length_lb_m, climbing climb_m
    double speed_mps, drag_lb_n, length_lb_m, climb_m, efficiency;
    double climb_max_m = 0.0;  // and climbing at most this
  };
  bool flyable = true;
  double energy_j = 0.0;
  std::vector<Power> powers;
  std::vector<Stretch> stretches;
};

class LegCostBound {
 public:
  struct Options {
    // Count the induced drag a leg's climb or descent cannot spare: the drag bound takes the lift of the
    // steepest flight-path angle over the whole leg, but the leg planner spreads the altitude change evenly
    // (docs/planning.md section 17). Off for the heuristics, whose seeded searches and measured figures
    // rest on the looser bound (they rank and prune with it); on for the certificate, which wants the
    // tightest bound it can prove.
    bool spread_climb = false;
    // Count what the pack loses inside itself (planning/pack_loss_bound.h): a leg's energy is then what
    // the bulk charge gives, and the budget grows by packLossAllowance(). Valid only as a sum over a whole
    // route from a state to home whose first leg is fromState() and the others profileBetween(); so for the
    // certificate alone. Off where it cannot be had: gusts, rally points, an efficiency of 0, or a leg whose
    // bound would fall below 0 (a route's sum holds, a clamped leg would not).
    bool pack_losses = false;
  };
  // The certificate's options: everything on.
  [[nodiscard]] static Options tightest() {
    Options o;
    o.spread_climb = true;
    o.pack_losses = true;
    return o;
  }
  explicit LegCostBound(const ReplanningProblem& problem) : LegCostBound(problem, Options()) {}
  LegCostBound(const ReplanningProblem& problem, Options options);

  // Leg from waypoint `from`, arrived at at its airspeed with any heading, to `to`; `shape` what else is
  // known of the path (every value of it must hold for the leg the simulator flies).
  // `along_wind`: in a steady wind (no gusts) bound the air path by the wind's component along the leg's
  // bearing (airPathAlong) instead of by its speed.
  [[nodiscard]] LegProfile profileBetween(const Waypoint& from, const Waypoint& to,
                                          const LegShape& shape = {}, bool along_wind = false) const;
  // Leg from a predicted state, using the segments the simulator will fly from it (exact up to a margin),
  // through the detour points it flies where a geofence is in force.
  [[nodiscard]] LegProfile profileFromState(const VehicleState& start, const Waypoint& to) const;
  // Leg from a state's position and airspeed, its heading unknown and the leg not planned (as from a
  // waypoint there): admissible for any flight the leg may take, the refusals of the leg planner included
  // (a leg the simulator cannot fly has no cost to undercut), gusts and detours round a geofence too.
  [[nodiscard]] LegProfile profileFromPoint(const VehicleState& start, const Waypoint& to) const;
  // The bounds of a profile when `max_voltage_v` bounds the terminal voltage over the leg (a larger value
  // gives a smaller, still valid, heat bound).
  [[nodiscard]] LegCost cost(const LegProfile& profile, double max_voltage_v) const;
  // With Options::pack_losses, the first leg of a route also carries its share of the climbs' potential.
  [[nodiscard]] LegCost fromState(const VehicleState& start, const Waypoint& to, double max_voltage_v) const;
  // With Options::pack_losses in force, what the budget of a route from `start` gains (0 otherwise).
  [[nodiscard]] double packLossAllowance(const VehicleState& start) const;
  [[nodiscard]] bool countsPackLosses() const { return pack_.has_value(); }

  // C_t (T_fail - T) of the monitored motor at a state (of the hotter one when both carry the same share).
  [[nodiscard]] double heatCapacity(const VehicleState& s) const;

  // Lower bound on the drag (N) at any speed in [v_lo, v_hi] and altitude in [z_lo, z_hi] (m above home),
  // at bank in [min_bank_rad, bank_rad] and flight-path angle up to `gamma_cap_rad` either way. Public for
  // the tests.
  [[nodiscard]] double dragLowerBound(double v_lo, double v_hi, double z_lo_m, double z_hi_m, double bank_rad,
                                      double gamma_cap_rad, double min_bank_rad = 0.0) const;
  // In a steady wind w: a stretch flown at airspeed v whose ground displacement is at least `ground_m` long
  // and within `spread_rad` of the bearing (ux, uy) (unit) moves along it at most at
  // v + |w| cos(max(0, phi - spread)), phi the angle between w and the bearing, so its air path is at least
  // ground v / that (airPathOver when that speed is not positive). Public for the tests.
  [[nodiscard]] double airPathAlong(double ground_m, double airspeed_mps, double ux, double uy,
                                    double spread_rad) const;
  // The steepest flight-path angle (rad) a leg's constant-speed part may show (the vehicle's limit plus the
  // margin of the re-aimed last straight).
  [[nodiscard]] double gammaCap() const { return gamma_cap_rad_; }
  // No wind and no gusts on this problem's path: the leg shapes of planning/heading_leg_bound.h apply.
  [[nodiscard]] bool calm() const { return wind_max_mps_ <= 0.0; }

 private:
  void addSpeedChange(double v0, double v1, double z_lo_m, double z_hi_m, LegProfile& profile) const;
  // dragLowerBound with the atmospheres at the two altitudes given (computed once for many speed bands).
  [[nodiscard]] double dragBetween(const AtmosphereSample& at_lo, const AtmosphereSample& at_hi, double v_lo,
                                   double v_hi, double bank_rad, double gamma_cap_rad,
                                   double min_bank_rad) const;
  // Sets up pack_ (Options::pack_losses) where it can be had.
  void setUpPackLosses();
  // L^2 / (q S pi e AR) x v^2: the induced drag of lift L in air of density rho, times the airspeed squared.
  [[nodiscard]] double inducedDragTimesV2(double lift_n, double rho_kgpm3) const;
  // The induced drag (N) of level, unbanked flight at airspeed v, in the densest air of a stretch whose
  // lowest point is z_lo_m above home (the least it can be there: rho is largest).
  [[nodiscard]] double levelInducedDrag(double v, double z_lo_m) const;
  // Adds the segments of `plan` (from `start` to `to`) as flown exactly; false when the wind stops the leg.
  bool addPlan(const VehicleState& start, const LegPlan& plan, const Waypoint& to, LegProfile& profile) const;
  // `extra_work_j`: drag work beyond drag_lb_n * length_lb_m that the stretch certainly does (turns).
  void addStretch(const LegProfile::Stretch& s, LegProfile& profile, double extra_work_j = 0.0) const;

  // In wind, a lower bound on the air path that covers `ground_m` at airspeed v: the ground speed is at most
  // v + w_max, so the flight lasts at least ground / (v + w_max) (calm air: the ground distance itself).
  [[nodiscard]] double airPathOver(double ground_m, double airspeed_mps) const;

  const ReplanningProblem* problem_;
  LegPlanner planner_;
  double wind_max_mps_ = 0.0;  // mean wind speed plus the largest gust the sample can meet
  bool gusts_ = false;
  double eta_m_ = 0.85;  // most favourable motor efficiency from now on
  double share_ = 0.5;   // smallest share of the pack current the monitored motor can carry
  int motor_ = 1;
  bool both_motors_ = false;  // both motors carry share_ at least: either one's limit applies
  double cooling_w_ = 0.0;    // h (T_fail - T_a): the most a motor below its limit can shed per second
  double gamma_cap_rad_ = 0.0;
  bool spread_climb_ = false;          // Options::spread_climb, and no gusts
  std::optional<PackLossBound> pack_;  // Options::pack_losses, where it can be had
};

}  // namespace pdm
