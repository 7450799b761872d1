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

namespace pdm {

std::vector<LandingNoReturn> rallyPointsOfNoReturn(const ReplanningProblem& problem,
                                                   const std::vector<int>& route,
                                                   const NoReturnOptions& options) {
  std::vector<LandingNoReturn> out;
  if (problem.terminals.size() < 2) return out;
  auto sim = problem.makeSimulator();
  std::vector<FlownLeg> legs;
  (void)flyRoute(*sim, problem.scenario, problem.start, route, nullptr, &legs);
  for (std::size_t t = 1; t < problem.terminals.size(); ++t) {
    const Waypoint& field = problem.waypoint(problem.terminals[t]);
    out.push_back({field.id, field.name, findPointOfNoReturn(*sim, field, legs, problem.start.t_s, options)});
  }
  return out;
}

}  // namespace pdm
