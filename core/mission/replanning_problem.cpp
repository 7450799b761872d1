// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/replanning_problem.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "mission/mission_flight.h"
#include "mission/route_target.h"
#include "pdm/error.h"
#include "sim/state_indices.h"

namespace pdm {

const Waypoint& ReplanningProblem::waypoint(int id) const {
  const Waypoint* w = findPlace(id);
  if (!w) throw std::out_of_range("no waypoint with id " + std::to_string(id));
  return *w;
}

const Waypoint* ReplanningProblem::findPlace(int id) const {
  for (const Waypoint& w : places)
    if (w.id == id) return &w;
  // A problem built by hand (tests) may leave places empty: the scenario's waypoints then.
  return places.empty() ? scenario.findWaypoint(id) : nullptr;
}

bool ReplanningProblem::isTerminal(int id) const {
  return std::find(terminals.begin(), terminals.end(), id) != terminals.end();
}

void ReplanningProblem::setPlaces() {
  places = scenario.waypoints;
  terminals = {home_id};
  for (const RallyPoint& r : scenario.rally_points) {
    places.push_back(rallyTarget(scenario, r));
    terminals.push_back(r.id);
  }
}

std::unique_ptr<Simulator> ReplanningProblem::makeSimulator(double dt_s) const {
  // A kinematic scenario's point has no airframe, battery or motors to integrate.
  if (!model)
    throw std::invalid_argument(
        "it is a kinematic scenario (an orienteering instance, docs/planning.md section 12): it can be planned "
        "(pdm plan, pdm bench op), not flown");
  SimulatorOptions options = sim_options;
  if (dt_s > 0.0) options.dt_s = dt_s;
  auto sim = std::make_unique<Simulator>(model, options);
  sim->setTimedFaults(timed_faults);
  sim->setDisturbance(disturbance);
  return sim;
}

namespace {

// The kinematic point plans its whole mission from home at take-off (it has no faults): the start is home,
// reached, its reward collected; the simulator is never built.
std::shared_ptr<const ReplanningProblem> kinematicProblem(const Scenario& scenario) {
  auto problem = std::make_shared<ReplanningProblem>();
  problem->scenario = scenario;
  const int end_id = scenario.endId();
  if (!scenario.findWaypoint(end_id))
    throw ConfigurationError("planning.end_id " + std::to_string(end_id) + " is not defined",
                             "/planning/end_id");
  // Its one terminal is planning.end_id (home unless the file says otherwise); it has no rally points.
  problem->places = scenario.waypoints;
  problem->terminals = {end_id};
  const Waypoint& home = *scenario.findWaypoint(1);
  VehicleState& s = problem->start;
  s.x_m = home.x_m;
  s.y_m = home.y_m;
  s.z_m = home.z_m;
  s.visited = {home.id};
  s.reward = home.reward;
  s.last_waypoint_id = home.id;
  s.min_margin = 1.0;
  for (const Waypoint& w : scenario.waypoints)
    if (w.id != problem->home_id && w.id != end_id) problem->candidates.push_back(w.id);
  return problem;
}

}  // namespace

std::shared_ptr<const ReplanningProblem> buildReplanningProblem(const Scenario& scenario) {
  if (!scenario.findWaypoint(1))
    throw ConfigurationError("scenario has no home waypoint (id 1)", "/waypoints");
  if (scenario.initial_route.empty() || scenario.initial_route.front() != 1)
    throw ConfigurationError("the initial route must start at home (id 1)", "/initial_route");
  if (scenario.kinematic) return kinematicProblem(scenario);
  auto problem = std::make_shared<ReplanningProblem>();
  problem->scenario = scenario;
  problem->setPlaces();
  problem->model = std::make_shared<const VehicleModel>(missionVehicle(scenario), scenario.home.alt_amsl_m);
  problem->sim_options = simulatorOptions(scenario);

  // The initial route up to the fault is history, flown as planned: the fence constrains the flight only
  // from the replanning point on (the fault's onset; take-off when none occurs).
  SimulatorOptions before = problem->sim_options;
  before.fence_from_s = std::numeric_limits<double>::infinity();
  Simulator sim(problem->model, before);
  const InitialFlight flight = flyInitialRoute(sim, scenario, true, &problem->pre_fault);
  problem->timed_faults = sim.timedFaults();
  if (flight.stopped_at_fault) {
    problem->fault_occurred = true;
    problem->fault_time_s = flight.fault_time_s;
    problem->start = flight.outcome.end;
  } else {
    // No fault during the initial route: replan the whole mission from take-off (faults with a time onset
    // still happen at their time). Whether the initial route itself failed is kept for information.
    if (flight.outcome.failure != FailureReason::NotHome) problem->initial_failure = flight.outcome.failure;
    problem->pre_fault = {};
    const Waypoint& home = *scenario.findWaypoint(1);
    const int first_id = scenario.initial_route.size() > 1 ? scenario.initial_route[1] : 1;
    const Waypoint* first = scenario.findWaypoint(first_id);
    problem->start = sim.missionStart(home, first ? *first : home);
  }
  // The route's margin counts from the replanning moment (docs/formats.md#command-line), and so does the
  // fence.
  problem->start.min_margin = marginIndex(*problem->model, problem->start);
  problem->sim_options.fence_from_s = problem->start.t_s;
  for (const Waypoint& w : scenario.waypoints)
    if (w.id != problem->home_id && !problem->start.hasVisited(w.id)) problem->candidates.push_back(w.id);
  return problem;
}

}  // namespace pdm
