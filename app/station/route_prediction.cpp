// SPDX-License-Identifier: GPL-3.0-or-later
#include "route_prediction.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "mission/mission_flight.h"
#include "mission/route_no_return.h"
#include "mission/route_prediction.h"

namespace pdm::station {
namespace {

// The simulator's own test for "a sample at the same time" (Simulator::recordSample).
constexpr double kSameTime_s = 1e-9;

// The core predicts from the replanning moment, the curves start at take-off. The core's first sample is the
// state at that moment, which the flight before the fault already ends with; one simulator flying on would
// not record it twice, so the join drops it and the result is what recording after pre_fault gave.
Trajectory fromTakeOff(const ReplanningProblem& problem, const Trajectory& after_fault) {
  Trajectory t = problem.pre_fault;
  auto first = after_fault.samples.begin();
  if (!t.samples.empty() && first != after_fault.samples.end() &&
      std::abs(first->t_s - t.samples.back().t_s) < kSameTime_s)
    ++first;
  t.samples.insert(t.samples.end(), first, after_fault.samples.end());
  t.events.insert(t.events.end(), after_fault.events.begin(), after_fault.events.end());
  return t;
}

// The initial route is flown from take-off, not from the replanning start, so no planner evaluation covers
// it: its summary comes from the flight itself.
Candidate summariseInitial(const ReplanningProblem& problem, const RouteOutcome& outcome, const Trajectory& t,
                           const Simulator& sim) {
  Candidate c;
  c.route = remainingInitialRoute(problem);
  c.feasible = outcome.ok();
  c.failure = outcome.failure;
  c.failure_time_s = outcome.failure_time_s;
  c.reward = outcome.end.reward;
  c.max_motor_temp_c = outcome.end.max_motor_temp_k - kCelsiusToKelvin;
  c.duration_s = outcome.ok() ? outcome.end.t_s : outcome.failure_time_s;
  c.margin = outcome.end.min_margin;  // from take-off, as `pdm simulate --initial --json` reports it
  if (!t.samples.empty()) {
    c.energy_index_end = t.samples.back().energy_index;
    c.health_index_end = t.samples.back().health_index;
  }
  c.energy_cost = sim.energyIndex(problem.start) - c.energy_index_end;
  c.health_cost = sim.healthIndex(problem.start) - c.health_index_end;
  return c;
}

}  // namespace

Trajectory predictTrajectory(const ReplanningProblem& problem, const std::vector<int>& route, double dt_s) {
  return fromTakeOff(problem, pdm::predictRoute(problem, route, dt_s).trajectory);
}

RoutePrediction predictCandidate(const ReplanningProblem& problem, const Candidate& candidate, double dt_s) {
  const pdm::RoutePrediction flown = pdm::predictRoute(problem, candidate.route, dt_s);
  RoutePrediction p;
  p.summary = candidate;
  p.trajectory = fromTakeOff(problem, flown.trajectory);
  // Without a fault the route is the whole mission from take-off: its first leg leaves home.
  p.legs = legTable(*problem.model, flown.legs,
                    problem.fault_occurred ? std::nullopt : std::optional<int>(problem.home_id));
  p.no_return = pointOfNoReturnAfterFault(problem, candidate.route);
  p.rally_no_return = rallyPointsOfNoReturn(problem, candidate.route);
  if (std::any_of(flown.legs.begin(), flown.legs.end(), [](const FlownLeg& l) { return !l.detour.empty(); }))
    for (const FlownLeg& l : flown.legs) p.detours.push_back(l.detour);
  return p;
}

RoutePrediction predictInitialRoute(const ReplanningProblem& problem, double dt_s) {
  RoutePrediction p;
  // flyInitialRoute sets the time-onset faults itself and resolves the leg onsets as it goes.
  auto sim = problem.makeSimulator(dt_s);
  std::vector<FlownLeg> legs;
  const InitialFlight flight = flyInitialRoute(*sim, problem.scenario, false, &p.trajectory, &legs);
  p.summary = summariseInitial(problem, flight.outcome, p.trajectory, *sim);
  p.legs = legTable(*problem.model, legs);
  p.no_return = pointOfNoReturnOfInitialRoute(problem);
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

MissionBaseline predictBaseline(const Scenario& scenario, double dt_s, int uncertain_samples) {
  MissionBaseline b;
  b.dt_s = dt_s;
  try {
    b.problem = buildReplanningProblem(scenario);
    b.initial = predictInitialRoute(*b.problem, dt_s);
    if (scenario.uncertainty && uncertain_samples > 0) {
      UncertainOptions o;
      o.samples = uncertain_samples;
      o.curve_dt_s = dt_s;
      o.no_return_samples = std::min(kNoReturnSamples, uncertain_samples);
      b.initial.uncertain = predictUncertain(b.problem, remainingInitialRoute(*b.problem), o);
      b.uncertain_samples = uncertain_samples;
    }
  } catch (const std::exception& e) {
    b.problem.reset();
    b.error = e.what();
  }
  return b;
}

}  // namespace pdm::station
