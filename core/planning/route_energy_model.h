// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The simulator rung's fast model (mission/flight_model.h, LegEstimator), the rung below it on the model
// ladder: a stand-in for the simulator's energy use that heuristics rank moves with (docs/planning.md section
// 8). Position, heading and airspeed follow closed-form segments that do not depend on the battery, so a leg
// is planned with the simulator's own leg planner from the kinematic state the previous leg ends in, and each
// segment's electrical power is the simulator's (sim/segment_power.h): the energy a leg draws from the pack
// is exact up to the speed change's quadrature. What it leaves out — the pack's internal loss, heating, a
// fault still to come — the caller calibrates against simulated routes. Borrows the problem; stateless,
// thread-safe.
#include "mission/flight_model.h"
#include "mission/replanning_problem.h"
#include "sim/leg_planner.h"
#include "sim/segment_kinematics.h"

namespace pdm {

class RouteEnergyModel : public LegEstimator {
 public:
  // LegEstimate::cost is the electrical energy drawn in joules, internal loss excluded.
  using Leg = LegEstimate;

  explicit RouteEnergyModel(const ReplanningProblem& problem);

  [[nodiscard]] Kinematics start() const override { return problem_->start.kinematics(); }
  // The leg from kinematic state `from` to waypoint `to_id` with the problem's present drive.
  [[nodiscard]] Leg leg(const Kinematics& from, int to_id) const;
  // The same (a leg depends on where the aircraft is and heads, not on which waypoint it left).
  [[nodiscard]] Leg leg(int /*from_id*/, const Kinematics& from, int to_id) const override {
    return leg(from, to_id);
  }

 private:
  const ReplanningProblem* problem_;
  LegPlanner planner_;
};

}  // namespace pdm
