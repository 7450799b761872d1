// SPDX-License-Identifier: GPL-3.0-or-later
#include "route_prediction.h"

#include <algorithm>
#include <exception>

#include "mission/mission_flight.h"

namespace pdm::station {
namespace {

Candidate summarise(const std::vector<int>& route, const RouteOutcome& outcome, const Trajectory& t,
                    double start_energy, double start_health) {
  Candidate c;
  c.route = route;
  c.feasible = outcome.ok();
  c.failure = outcome.failure;
  c.failure_time_s = outcome.failure_time_s;
  c.reward = outcome.end.reward;
  c.max_motor_temp_c = outcome.end.max_motor_temp_k - kCelsiusToKelvin;
  c.duration_s = outcome.ok() ? outcome.end.t_s : outcome.failure_time_s;
  if (!t.samples.empty()) {
    c.energy_index_end = t.samples.back().energy_index;
    c.health_index_end = t.samples.back().health_index;
  }
  c.energy_cost = start_energy - c.energy_index_end;
  c.health_cost = start_health - c.health_index_end;
  return c;
}

std::unique_ptr<Simulator> simulatorFor(const ReplanningProblem& problem, double dt_s) {
  SimulatorOptions options = problem.sim_options;
  if (dt_s > 0.0) options.dt_s = dt_s;
  auto sim = std::make_unique<Simulator>(problem.model, options);
  sim->setTimedFaults(problem.timed_faults);
  return sim;
}

}  // namespace

RoutePrediction predictRoute(const ReplanningProblem& problem, const std::vector<int>& route, double dt_s) {
  RoutePrediction p;
  p.trajectory = problem.pre_fault;
  auto sim = simulatorFor(problem, dt_s);
  const double start_energy = sim->energyIndex(problem.start);
  const double start_health = sim->healthIndex(problem.start);
  const RouteOutcome outcome = flyRoute(*sim, problem.scenario, problem.start, route, &p.trajectory);
  p.summary = summarise(route, outcome, p.trajectory, start_energy, start_health);
  return p;
}

RoutePrediction predictInitialRoute(const ReplanningProblem& problem, double dt_s) {
  RoutePrediction p;
  Scenario scenario = problem.scenario;
  if (dt_s > 0.0) scenario.simulation.dt_s = dt_s;
  Simulator sim(problem.model, simulatorOptions(scenario));
  const InitialFlight flight = flyInitialRoute(sim, scenario, false, &p.trajectory);
  p.summary = summarise(remainingInitialRoute(problem), flight.outcome, p.trajectory,
                        sim.energyIndex(problem.start), sim.healthIndex(problem.start));
  return p;
}

std::vector<int> remainingInitialRoute(const ReplanningProblem& problem) {
  const std::vector<int>& route = problem.scenario.initial_route;
  const std::vector<int>& visited = problem.start.visited;
  // Skip the leading waypoints already reached in order; the rest is still ahead.
  std::size_t i = 1;
  while (i < route.size() && std::find(visited.begin(), visited.end(), route[i]) != visited.end() &&
         i + 1 < route.size())
    ++i;
  return {route.begin() + static_cast<std::ptrdiff_t>(std::min(i, route.size())), route.end()};
}

MissionBaseline predictBaseline(const Scenario& scenario, double dt_s) {
  MissionBaseline b;
  try {
    b.problem = buildReplanningProblem(scenario);
    b.initial = predictInitialRoute(*b.problem, dt_s);
  } catch (const std::exception& e) {
    b.problem.reset();
    b.error = e.what();
  }
  return b;
}

}  // namespace pdm::station
