// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Full-trajectory predictions for the curves, the map's tracks, the leg table and the candidate list: a
// planned route flown from the state at the fault (after the recorded pre-fault flight), and the initial
// route flown on with the fault, as the baseline a plan is compared with; each with its legs and its point
// of no return (a few hundred direct returns: this is why it is computed here, off the GUI thread).
// Qt-free; each call builds its own Simulators, so any thread may call.
#include <memory>
#include <string>
#include <vector>

#include "mission/leg_table.h"
#include "mission/point_of_no_return.h"
#include "mission/replanning_problem.h"
#include "mission/route_no_return.h"
#include "planning/plan_result.h"
#include "sim/trajectory.h"
#include "uncertain_prediction.h"

namespace pdm::station {

struct RoutePrediction {
  Candidate summary;      // the whole mission's outcome along this route
  Trajectory trajectory;  // from take-off: the flight up to the fault, then the route
  // The legs after the fault for a planned route; every leg from take-off for the initial route.
  std::vector<LegRow> legs;
  PointOfNoReturn no_return;  // at the scenario's dt, whatever the curves' output interval
  // A planned route's points of no return toward each rally point (empty without rally points), and the
  // detour points each of its legs flies around the geofence (empty: none detours).
  std::vector<LandingNoReturn> rally_no_return;
  std::vector<std::vector<Waypoint>> detours;
  // Under the scenario's uncertainty (null without an uncertainty block): P(failure), bands, failed samples.
  std::shared_ptr<const UncertainPrediction> uncertain;
  // False for a kinematic scenario's row (docs/planning.md section 12): planned, nothing flown, only the
  // summary is set.
  [[nodiscard]] bool flown() const { return !trajectory.samples.empty(); }
};

// dt_s > 0 overrides the output interval of the part after the fault (denser or sparser curves).
// The trajectory from take-off of `route` flown after the fault (the core's pdm::predictRoute).
[[nodiscard]] Trajectory predictTrajectory(const ReplanningProblem& problem, const std::vector<int>& route,
                                           double dt_s = 0.0);
// A ranked candidate of a plan with its trajectory; the summary is the planner's own evaluation.
[[nodiscard]] RoutePrediction predictCandidate(const ReplanningProblem& problem, const Candidate& candidate,
                                               double dt_s = 0.0);
// The initial route from take-off with every fault, as if nothing were replanned.
[[nodiscard]] RoutePrediction predictInitialRoute(const ReplanningProblem& problem, double dt_s = 0.0);
// The ids of the initial route still ahead at the replanning moment.
[[nodiscard]] std::vector<int> remainingInitialRoute(const ReplanningProblem& problem);

// What one document state costs to fly before any plan: the replanning problem (take-off -> fault) and the
// initial route's prediction. Built once per state and shared, read-only, by the views and the plan job.
struct MissionBaseline {
  std::shared_ptr<const ReplanningProblem> problem;
  RoutePrediction initial;
  double dt_s = 0.0;  // the output interval `initial` was predicted with (0: the scenario's)
  int uncertain_samples = 0;  // the Monte-Carlo samples of initial.uncertain (0: none)
  std::string error;  // the scenario could not be flown (e.g. no home); problem is null then
};
// `uncertain_samples` > 0 and an uncertainty block: the initial route also under uncertainty.
[[nodiscard]] MissionBaseline predictBaseline(const Scenario& scenario, double dt_s = 0.0, int uncertain_samples = 0);

}  // namespace pdm::station
