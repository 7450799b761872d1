// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/route_no_return.h"

#include "mission/mission_flight.h"

namespace pdm {

PointOfNoReturn pointOfNoReturnAfterFault(const ReplanningProblem& problem, const std::vector<int>& route,
                                          const NoReturnOptions& options) {
  auto sim = problem.makeSimulator();
  std::vector<FlownLeg> legs;
  (void)flyRoute(*sim, problem.scenario, problem.start, route, nullptr, &legs);
  return findPointOfNoReturn(*sim, problem.waypoint(problem.home_id), legs, problem.start.t_s, options);
}

PointOfNoReturn pointOfNoReturnOfInitialRoute(const ReplanningProblem& problem,
                                              const NoReturnOptions& options) {
  auto sim = problem.makeSimulator();
  std::vector<FlownLeg> legs;
  (void)flyInitialRoute(*sim, problem.scenario, false, nullptr, &legs);
  const double from_t_s = problem.fault_occurred ? problem.fault_time_s : 0.0;
  return findPointOfNoReturn(*sim, problem.waypoint(problem.home_id), legs, from_t_s, options);
}

}  // namespace pdm
