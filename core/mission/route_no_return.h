// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The point of no return (mission/point_of_no_return.h) of the two kinds of route a replanning problem
// has: a route flown after the fault from the replanning moment, and the initial route flown on from
// take-off with its faults. Each call flies the route once more, unrecorded, at the scenario's dt, with its
// own Simulator, so the command line and the station get the same answer and any thread may call.
#include <string>
#include <vector>

#include "mission/point_of_no_return.h"
#include "mission/replanning_problem.h"

namespace pdm {

// Searched from problem.start (the fault's onset; take-off when no fault occurs).
[[nodiscard]] PointOfNoReturn pointOfNoReturnAfterFault(const ReplanningProblem& problem,
                                                        const std::vector<int>& route,
                                                        const NoReturnOptions& options = {});
// Searched from the first fault's onset (from take-off when none occurs during the flight).
[[nodiscard]] PointOfNoReturn pointOfNoReturnOfInitialRoute(const ReplanningProblem& problem,
                                                            const NoReturnOptions& options = {});

// The point of no return of a route after the fault toward each rally point of the problem: the end of the
// first interval in which a direct flight to that landing site (as mission/route_target.h flies it) is
// predicted to land ("no return home, but field B reachable until 5:40").
struct LandingNoReturn {
  int id = 0;
  std::string name;
  PointOfNoReturn point;
};
[[nodiscard]] std::vector<LandingNoReturn> rallyPointsOfNoReturn(const ReplanningProblem& problem,
                                                                 const std::vector<int>& route,
                                                                 const NoReturnOptions& options = {});

}  // namespace pdm
