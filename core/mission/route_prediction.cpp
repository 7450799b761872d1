// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/route_prediction.h"

#include <algorithm>

namespace pdm {
namespace {

// The sample recorded at time t (the simulator records one at every event), or the last one before it.
const TrajectorySample* sampleAt(const Trajectory& trajectory, double t_s) {
  const auto it = std::upper_bound(trajectory.samples.begin(), trajectory.samples.end(), t_s + 1e-6,
                                   [](double t, const TrajectorySample& s) { return t < s.t_s; });
  return it == trajectory.samples.begin() ? nullptr : &*std::prev(it);
}

}  // namespace

RoutePrediction predictRoute(const ReplanningProblem& problem, const std::vector<int>& route, double dt_s) {
  RoutePrediction p;
  p.arrivals.resize(route.size());
  auto sim = problem.makeSimulator(dt_s);
  p.outcome = flyRoute(*sim, problem.scenario, problem.start, route, &p.trajectory, &p.legs);

  // Each leg flown to its end adds one WaypointReached event, in route order.
  std::size_t entry = 0;
  for (const TrajectoryEvent& e : p.trajectory.events) {
    if (e.type != TrajectoryEvent::Type::WaypointReached || entry >= route.size()) continue;
    WaypointArrival& a = p.arrivals[entry++];
    a.t_s = e.t_s;
    if (const TrajectorySample* s = sampleAt(p.trajectory, e.t_s)) {
      a.soc = s->soc;
      a.motor_temp_c = std::max(s->motor1_temp_c, s->motor2_temp_c);
    }
  }
  return p;
}

}  // namespace pdm
