// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/pack_loss_bound.h"

#include <algorithm>
#include <cmath>

#include "model/atmosphere.h"

namespace pdm {

PackLossBound::PackLossBound(const ReplanningProblem& problem, double current_a, double voltage_v,
                             double k_max, double z_ref_m, double slack_m)
    : a_(std::max(0.0, current_a)),
      v_(voltage_v),
      k_max_(k_max),
      z_ref_(z_ref_m),
      z_end_(problem.waypoint(problem.home_id).z_m),
      slack_(slack_m) {
  const BatteryModel& battery = problem.model->battery();
  const BatteryParams& b = battery.params();
  r_s_ = b.Rs;
  c_s_ = b.Cs;
  c_cp_ = b.Ccp;
  // R_cp is monotone in the state of charge: its least over the flight is at one end of [0, start].
  const double soc_top = std::max(1.0, battery.soc(problem.start.battery.q_b));
  r_cp_min_ =
      std::max(0.0, std::min(battery.polarisationResistance(0.0), battery.polarisationResistance(soc_top)));
  r_ = r_s_ + r_cp_min_;
  mass_g_ = problem.model->params().mass_kg * kGravity_mps2;
}

double PackLossBound::stretch(double speed_mps, double drag_lb_n, double length_lb_m, double climb_max_m,
                              double efficiency) const {
  const double per_metre = 2.0 * a_ * drag_lb_n / (efficiency * v_) - a_ * a_ / speed_mps;
  const double k = 2.0 * a_ * mass_g_ / (efficiency * v_);
  return r_ * (std::max(0.0, length_lb_m) * per_metre + (k - k_max_) * climb_max_m);
}

double PackLossBound::power(double duration_s, double power_lb_w) const {
  return r_ * duration_s * (2.0 * a_ * power_lb_w / v_ - a_ * a_);
}

double PackLossBound::firstLeg(double to_z_m) const {
  return r_ * k_max_ * (z_ref_ - to_z_m);
}

double PackLossBound::allowance(const VehicleState& start) const {
  const double u_s = start.battery.q_cs / c_s_;
  const double u_cp = start.battery.q_cp / c_cp_;
  const double branches = 0.5 * c_s_ * std::pow(2.0 * a_ * r_s_ - u_s, 2) +
                          0.5 * c_cp_ * std::pow(2.0 * a_ * r_cp_min_ - u_cp, 2);
  // The legs after the first climb, together, by z_end - z_1 >= (z_end - slack) - (z_1's waypoint + slack).
  return branches + r_ * k_max_ * (z_ref_ - z_end_ + 2.0 * slack_);
}

}  // namespace pdm
