// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One planning run as data, and the function that executes it: build the replanning problem (or take the
// baseline's, when it was built from the same scenario), run the core's planning service on it
// (planning/plan_service.h: the planner from the registry with the given parameter values, the risk-aware
// problem, the stop condition, the ranked candidates), then predict the full trajectories of the initial
// route and of every ranked candidate for the curves. Qt-free; the planner runner calls executePlanJob() on
// its worker thread, the offscreen mode calls it directly.
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mission/scenario.h"
#include "planning/plan_result.h"
#include "planning/progress_sink.h"
#include "planning/stop_condition.h"
#include "route_prediction.h"

namespace pdm::station {

struct PlanJob {
  Scenario scenario;
  std::string planner;
  std::map<std::string, std::string> params;  // NAME -> VALUE as text, checked against the declarations
  StopCondition stop;                         // copies share the stop flag: keep one to cancel
  double curve_dt_s = 0.0;                    // > 0: output interval of the predicted curves
  // How many ranked candidates get full trajectories: all of them (a plan ranks 20 at most, and the best),
  // so that showing a row never simulates on the GUI thread.
  std::size_t predicted_candidates = std::numeric_limits<std::size_t>::max();
  // The baseline of the document state, when there is one: its problem (and, at the same curve_dt_s, its
  // initial prediction) is used instead of flying take-off -> fault again. Ignored unless it was built from
  // a scenario equal to `scenario`. Immutable, so the planner thread may read it while the GUI does.
  std::shared_ptr<const MissionBaseline> baseline;
  // Risk-aware planning (docs/uncertainty.md section 5), when risk > 0 and the scenario has an uncertainty block:
  // at most floor(risk K) of K planning samples may fail on the route. 0: the deterministic problem.
  double risk = 0.0;
  int risk_samples = 100;
  // Monte-Carlo samples of each route's prediction under uncertainty (the evaluation stream); 0: none.
  int prediction_samples = 200;
};

// Ranked candidates predicted under uncertainty (the rest show no P(failure)): each costs
// prediction_samples flights.
inline constexpr std::size_t kUncertainCandidates = 10;


struct PlanOutcome {
  std::shared_ptr<const ReplanningProblem> problem;  // the planner's (with its samples when risk-aware)
  PlanResult result;
  RoutePrediction initial;
  std::vector<RoutePrediction> candidates;  // for result.candidates[0 .. n)
  std::string error;                        // set when the run could not start (bad parameter, ...)
  [[nodiscard]] bool ok() const { return error.empty(); }
};

[[nodiscard]] PlanOutcome executePlanJob(const PlanJob& job, ProgressSink* progress);

}  // namespace pdm::station
