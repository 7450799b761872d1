// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The one planning pipeline (docs/planning.md section 16) that `pdm plan`, the public API's plan(), the
// station's plan job and the mission loop's decision maker all run: the planner from the registry with its
// parameters, the risk-aware problem (the scenario's planning samples, or samples the caller drew), the
// search under the stop condition and its budgets, the candidates ranked by the one tie rule, and the
// optional out-of-sample check of the chosen route. runPlan() blocks its caller; `stop` and the progress sink
// reach it from other threads. Units: seconds, SI.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mission/replanning_problem.h"
#include "mission/uncertainty_settings.h"
#include "planning/plan_result.h"
#include "planning/plan_termination.h"
#include "planning/planner_params.h"
#include "planning/planner_registry.h"
#include "planning/progress_sink.h"
#include "planning/stop_condition.h"
#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty/prediction_summary.h"

namespace pdm {

// The out-of-sample check: the chosen route flown on fresh samples of the evaluation stream. A risk-aware
// plan uses its chance options' seed, threads and risk instead of these.
struct PlanEvaluation {
  int samples = 200;
  std::uint64_t seed = 1;
  int threads = 1;
};

struct PlanServiceRequest {
  std::shared_ptr<const ReplanningProblem> problem;  // the nominal problem (required)
  std::string planner;                               // a name the registry knows (resolvePlanner)
  PlannerParams params;                              // the planner's; no specs: the registry's defaults
  StopCondition stop;                                // copies share its token: keep one to cancel
  // Budgets added to `stop` (the first condition to hold ends the search).
  std::optional<long> max_calls, max_legs;
  std::optional<double> time_limit_s;
  ProgressSink* progress = nullptr;  // may be null; to cancel, stop.requestStop() (termination Cancelled)
  // The scenario's uncertainty (its defaults when it has none): the planning samples of `chance` and the
  // evaluation samples are drawn from it.
  UncertaintySettings uncertainty;
  // Risk-aware on the scenario's planning samples (chanceConstrainedProblem) ...
  std::optional<ChanceOptions> chance;
  // ... or on samples the caller drew (the decision maker's belief particles). At most one of the two.
  std::shared_ptr<const ChanceConstraint> chance_samples;
  std::optional<PlanEvaluation> evaluation;
};

struct PlanServiceResult {
  std::string planner;
  std::shared_ptr<const ReplanningProblem> problem;  // the one solved (with its samples when risk-aware)
  // The planner's result with result.planner = planner and result.candidates ranked (rankCandidates).
  PlanResult result;
  PlanTermination termination = PlanTermination::Exhausted;
  std::vector<int> visited;               // every id reached over the mission with the best route
  std::optional<PredictionSummary> eval;  // when an evaluation was asked for and a route was found
};

// `name`, or the registry's default when it is empty. Throws ConfigurationError("unknown planner 'x'
// (available: a, b, ...)", "planner") for a name the registry does not know.
[[nodiscard]] std::string resolvePlanner(const PlannerRegistry& registry, const std::string& name);

// Whether the planner's parameters declare `name` (a `seed` only some planners have).
[[nodiscard]] bool declaresParam(const PlannerParams& params, const std::string& name);

// The planner's parameters from the registry, then `seed` where the planner declares one, then `values`
// (NAME -> VALUE as text; they win). Throws ConfigurationError whose where() is the parameter's name.
[[nodiscard]] PlannerParams plannerParams(const PlannerRegistry& registry, const std::string& planner,
                                          const std::optional<std::string>& seed,
                                          const std::map<std::string, std::string>& values);

// The one tie rule of a ranked list (docs/planning.md section 10): row 1 is the planner's answer,
// best_route, which its own rule chose (the paper's planners keep the first route found among equal
// rewards); the others follow by planning/route_score.h's margin rule (higher reward, then fewer failures,
// then the larger margin), in a stable order. Every caller shows this list, so a tie reads the same
// everywhere.
void rankCandidates(PlanResult& result);

// Runs the pipeline. Throws ConfigurationError for an unknown planner and std::invalid_argument for invalid
// chance options; a route that does not get home is an outcome (result.has_solution false), not an error.
[[nodiscard]] PlanServiceResult runPlan(const PlanServiceRequest& request);

}  // namespace pdm
