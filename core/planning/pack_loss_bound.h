// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A lower bound on what the pack loses inside itself along a route (docs/planning.md section 17), for the
// certificate: the budget (planning/battery_energy_budget.h) bounds the energy the bulk charge gives,
// int V_b i_b dt, and the legs' bounds the energy delivered at the terminals, int V i dt; the difference is
// dissipated in the circuit's two RC branches (and its parallel resistance, left out). Per branch, R and C,
// with its resistor's current w (i_b = C du/dt + w, u = R w): R w^2 >= R (2 a w - a^2) for one current
// a >= 0 fixed over the whole route integrates to R (2 a (Q - C (u_end - u_start)) - a^2 T), Q the charge;
// the capacitor's own energy changes by C (u_end^2 - u_start^2) / 2; and u_end^2 C / 2 - 2 a R C u_end is at
// least -2 a^2 R^2 C. So the branch loses at least the sum over the legs of R (2 a Q_leg - a^2 T_leg), less
// C (2 a R - u_start)^2 / 2 once (the start's allowance). With i >= p / V_max and p at least the legs'
// power bounds, each leg's term follows from its profile (planning/leg_cost_bound.h): a constant-speed
// stretch of length L >= L_lb at drag D, speed v and efficiency eta contributes
// L (2 a D / (eta V) - a^2 / v) + k dz, k = 2 a m g / (eta V); with a <= 2 D v / (eta V) on every stretch
// the first part grows with L, so L_lb serves. The climb parts k dz are a potential once written as
// k_max dz + (k - k_max) dz: the first sums, over the legs after the first, to k_max (z_end - z_1), which
// the first leg and the allowance carry; the second is >= 0 on descents and small against the climb's own
// energy. Immutable, thread-safe.
#include "mission/replanning_problem.h"
#include "sim/vehicle_state.h"

namespace pdm {

class PackLossBound {
 public:
  // `current_a`: the tangent's a (at most twice the least level-flight current of any stretch);
  // `voltage_v`: an upper bound on the terminal voltage for the whole flight; `k_max`: the largest
  // 2 a m g / (eta V) over the stretches' speeds (per metre of climb); `z_ref_m`: an altitude at least that
  // of every place; `slack_m`: how far a leg's ends may lie from its waypoints.
  PackLossBound(const ReplanningProblem& problem, double current_a, double voltage_v, double k_max,
                double z_ref_m, double slack_m);

  // The stretch's term: L_lb (2 a D / (eta V) - a^2 / v) + (k - k_max) dz_max (J, after R); dz_max an upper
  // bound on its climb. The caller guarantees 2 a D / (eta V) >= a^2 / v.
  [[nodiscard]] double stretch(double speed_mps, double drag_lb_n, double length_lb_m, double climb_max_m,
                               double efficiency) const;
  // A stretch of known duration whose electrical power is at least `power_lb_w`.
  [[nodiscard]] double power(double duration_s, double power_lb_w) const;
  // What the first leg of a route, into waypoint altitude `to_z_m`, carries of the potential (>= 0).
  [[nodiscard]] double firstLeg(double to_z_m) const;
  // What the budget gains from a state on (the branches' allowance and the potential's constant), >= 0.
  [[nodiscard]] double allowance(const VehicleState& start) const;

 private:
  double a_, v_, k_max_, z_ref_, z_end_, slack_;
  double r_;                // R_s plus the least R_cp the flight can see
  double r_s_, c_s_;        // the ohmic branch
  double r_cp_min_, c_cp_;  // the polarisation branch at its least resistance
  double mass_g_;           // m g
};

}  // namespace pdm
