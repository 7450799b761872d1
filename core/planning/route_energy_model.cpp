// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/route_energy_model.h"

#include "sim/last_straight.h"
#include "sim/segment_power.h"

namespace pdm {

RouteEnergyModel::RouteEnergyModel(const ReplanningProblem& problem)
    : problem_(&problem), planner_(*problem.model, problem.sim_options.home_alt_amsl_m) {}

RouteEnergyModel::Leg RouteEnergyModel::leg(const Kinematics& from, int to_id) const {
  Leg out;
  const Waypoint* to = problem_->scenario.findWaypoint(to_id);
  if (!to) return out;
  VehicleState s = problem_->start;
  s.setKinematics(from);
  const LegPlan plan = planner_.plan(s, *to);
  if (!plan.ok()) return out;
  const VehicleModel& model = *problem_->model;
  const DriveConfig& drive = s.drive;
  Kinematics k = from;
  for (const FlightSegment& planned : plan.segments) {
    FlightSegment seg = planned;
    if (seg.ends_at_target) {
      // Re-aimed from where the turn really ended, as the simulator flies it.
      const AimedStraight last = aimLastStraight(planned, k, *to);
      if (!last.aimed()) break;
      seg = last.segment;
      k.heading_rad = last.heading_rad;
    }
    const double t = seg.duration_s;
    if (seg.kind == SegmentKind::Accelerate) {
      // Simpson's rule over the linear change of speed.
      const double v0 = seg.start_speed_mps, v1 = v0 + seg.accel_mps2 * t;
      out.cost +=
          t / 6.0 *
          (segmentPower(model, seg, v0, drive) + 4.0 * segmentPower(model, seg, 0.5 * (v0 + v1), drive) +
           segmentPower(model, seg, v1, drive));
    } else {
      out.cost += segmentPower(model, seg, seg.start_speed_mps, drive) * t;
    }
    out.duration_s += t;
    k = kinematicsAfter(seg, k, t);
  }
  out.end = k;
  out.end.x_m = to->x_m;
  out.end.y_m = to->y_m;
  out.end.z_m = to->z_m;
  out.end.airspeed_mps = to->airspeed_mps;
  out.flyable = true;
  return out;
}

}  // namespace pdm
