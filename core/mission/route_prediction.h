// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the simulator predicts for one route flown after the fault: the outcome, the recorded trajectory, and
// per entry of the route its arrival time, state of charge and motor temperature (for the route export and
// its CSV). A route predicted to fail keeps the arrivals before the failure. Plain data; predictRoute makes
// its own Simulator, so calls from different threads are independent.
#include <optional>
#include <vector>

#include "mission/mission_flight.h"
#include "mission/replanning_problem.h"
#include "sim/trajectory.h"

namespace pdm {

struct WaypointArrival {
  std::optional<double> t_s;           // mission time of arrival
  std::optional<double> soc;           // state of charge at arrival, in [0, 1]
  std::optional<double> motor_temp_c;  // the hotter motor's housing temperature at arrival
};

struct RoutePrediction {
  RouteOutcome outcome;
  std::vector<WaypointArrival> arrivals;  // one per entry of the route; empty values after a failure
  Trajectory trajectory;                  // the flight of the route from the replanning start
  std::vector<FlownLeg> legs;             // the legs flown, in order (the first leaves problem.start)
};

// Flies `route` (ids after the fault, ending at home) from problem.start (the fault's onset, or take-off
// when the scenario has no fault on its initial route). dt_s > 0 overrides the output interval of the
// recorded trajectory (ReplanningProblem::makeSimulator).
[[nodiscard]] RoutePrediction predictRoute(const ReplanningProblem& problem, const std::vector<int>& route,
                                           double dt_s = 0.0);

}  // namespace pdm
