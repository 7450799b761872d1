// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A fast stand-in for the simulator's energy use that heuristics rank moves with (docs/planning.md section 8).
// Position, heading and airspeed follow closed-form segments that do not depend on the battery, so a leg is
// planned with the simulator's own leg planner from the kinematic state the previous leg ends in, and each
// segment's electrical power is the simulator's (sim/segment_power.h): the energy a leg draws from the pack
// is exact up to the speed change's quadrature. What it leaves out — the pack's internal loss, heating, a
// fault still to come — the caller calibrates against simulated routes. Borrows the problem; stateless,
// thread-safe.
#include "mission/replanning_problem.h"
#include "sim/leg_planner.h"
#include "sim/segment_kinematics.h"

namespace pdm {

class RouteEnergyModel {
 public:
  struct Leg {
    bool flyable = false;   // false: the leg planner refuses the leg (stall, thrust)
    double energy_j = 0.0;  // electrical energy drawn, internal loss excluded
    double duration_s = 0.0;
    Kinematics end;  // where the leg ends: at the target, heading along the last straight
  };

  explicit RouteEnergyModel(const ReplanningProblem& problem);

  [[nodiscard]] Kinematics start() const { return problem_->start.kinematics(); }
  // The leg from kinematic state `from` to waypoint `to_id` with the problem's present drive.
  [[nodiscard]] Leg leg(const Kinematics& from, int to_id) const;

 private:
  const ReplanningProblem* problem_;
  LegPlanner planner_;
};

}  // namespace pdm
