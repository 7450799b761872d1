// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Planning (docs/api.md): a PlanRequest in, a PlanReport out, in the manner of Ceres' Solver::Options and
// Solver::Summary. plan() runs the pipeline of `pdm plan`: the planner from the registry with its parameters,
// the risk-aware (chance-constrained) problem when asked or when the scenario is stochastic, the search under
// its stop conditions, the ranked candidates, and optionally an out-of-sample evaluation. toJson() of the
// report is the object `pdm plan --json` prints. plan() blocks its caller; `stop` and `progress` reach it
// from other threads. Units: seconds, SI.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "pdm/export.h"
#include "pdm/scenario.h"

namespace pdm::api {

// What a running planner reports now and then (from its own thread).
struct PlanProgress {
  long iteration = 0;
  long calls = 0;  // simulator calls so far
  long legs = 0;   // legs integrated so far
  double elapsed_s = 0.0;
  double fraction = -1.0;  // share of the search done, in [0, 1]; -1 when unknown
  bool has_solution = false;
  double best_reward = 0.0;
  std::vector<int> best_route;
};

struct PDM_API PlanRequest {
  Scenario scenario;                          // required
  std::string planner;                        // "" = defaultPlanner()
  std::map<std::string, std::string> params;  // NAME -> VALUE, as `--param NAME=VALUE` (planners())
  // Stop conditions; the first to hold ends the search, which returns its best route so far.
  std::optional<double> time_limit_s;  // > 0
  std::optional<long> max_calls;       // >= 1, simulator calls
  std::optional<long> max_legs;        // >= 1, legs integrated
  // Risk-aware planning (docs/uncertainty.md): at most floor(risk K) of K planning samples may fail on the
  // route. Unset: risk-aware only in a stochastic scenario, at its uncertainty.risk.
  std::optional<double> risk;  // in (0, 1)
  std::optional<int> samples;  // K in [1, 1000000]; default uncertainty.samples
  // Seeds the uncertainty samples (default simulation.seed) and sets the planner's `seed` parameter where it
  // declares one (params["seed"] still wins).
  std::optional<std::uint64_t> seed;
  // Fly the chosen route on N fresh samples (the evaluation stream): PlanReport::eval.
  std::optional<int> eval_samples;  // in [1, 1000000]
  int threads = 0;                  // workers of the sampled evaluator; 0: the machine's
  std::stop_token stop;             // request_stop() on its source cancels: termination Cancelled
  // Called from the planner's thread; returning false stops the search (termination Cancelled).
  std::function<bool(const PlanProgress&)> progress;

  // Throws pdm::ConfigurationError naming the first field that breaks its rule (the planner and its
  // parameters are checked by plan()).
  void validate() const;
};

// Why the search ended.
enum class Termination {
  Optimal,    // the planner proved its route optimal
  Exhausted,  // the planner finished its own search (its iterations, its tree) without proving more
  TimeLimit,  // time_limit_s
  CallLimit,  // max_calls
  LegLimit,   // max_legs
  Cancelled,  // stop was requested, or progress returned false
};
[[nodiscard]] PDM_API const char* terminationName(
    Termination t) noexcept;  // "optimal", "exhausted", "time", ...

enum class PlanStatus { Optimal, Feasible, Infeasible, Stopped };  // as `pdm plan --json` "status"
[[nodiscard]] PDM_API const char* planStatusName(PlanStatus s) noexcept;

// One route the planner found, with its predicted outcome.
struct Candidate {
  std::vector<int> route;  // ids after the fault, ending at home (1)
  bool feasible = false;
  std::string failure;  // "" when feasible, else the reason (motor_temperature, end_of_discharge, ...)
  double failure_time_s = 0.0;
  double reward = 0.0;  // the whole mission's
  double energy_cost = 0.0, health_cost = 0.0;
  double energy_index_end = 0.0, health_index_end = 0.0;
  double max_motor_temp_c = 0.0;
  double duration_s = 0.0;  // mission time at landing or failure
  double margin = 0.0;      // min over the flight after the fault of min(h_e, h_h)
  int samples = 1;          // planning samples it was evaluated on (1: deterministic)
  int failures = 0;         // of them, the failed ones
};

struct AnytimePoint {
  long calls = 0;
  long legs = 0;
  double elapsed_s = 0.0;
  double best_reward = 0.0;
};

// The risk-aware part (set when the plan was risk-aware).
struct RiskSummary {
  double risk = 0.05;
  int samples = 0;
  std::uint64_t seed = 1;
  int allowed = 0;                  // floor(risk samples)
  std::optional<int> failures;      // of the chosen route on the planning samples
  std::optional<double> p_failure;  // failures / samples
};

// The out-of-sample evaluation of the chosen route.
struct EvalSummary {
  int samples = 0;
  int failures = 0;
  double p_failure = 0.0;
  double p_failure_upper = 0.0;  // one-sided 95 % Clopper-Pearson bound
};

struct PDM_API PlanReport {
  std::string planner;
  PlanStatus status = PlanStatus::Infeasible;
  Termination termination = Termination::Exhausted;
  bool has_solution = false;
  std::vector<int> route;             // the best route, ending at home; empty without a solution
  double reward = 0.0;                // the whole mission's; 0 without a solution
  std::vector<int> visited;           // every id reached over the mission with `route`
  std::optional<Candidate> best;      // details of `route`
  std::vector<Candidate> candidates;  // distinct feasible routes, `route` first, then by reward
  long calls = 0, calls_unique = 0, legs = 0, legs_uncached = 0, integrator_steps = 0, iterations = 0;
  double wall_s = 0.0;                // the planner's own time
  std::vector<AnytimePoint> history;  // one point per improvement of the best reward
  std::optional<RiskSummary> risk;
  bool eval_requested = false;  // eval_samples was given (the JSON then has "eval", null without a route)
  std::optional<EvalSummary> eval;
  std::vector<std::string> warnings;  // what `pdm plan` prints on stderr as "warning: ..."

  // One line: "exact: optimal, route 4,5,8,1, reward 40 (1234 calls, 0.8 s)", or what stopped it.
  [[nodiscard]] std::string summary() const;
};

// Throws pdm::ConfigurationError for an invalid request, an unknown planner or a parameter it does not take
// (where(): the field or parameter name). A route that does not get home is an outcome, not an error.
[[nodiscard]] PDM_API PlanReport plan(const PlanRequest& request);

// The JSON object `pdm plan SCENARIO --json` prints for the same request (its keys: docs/formats.md).
[[nodiscard]] PDM_API std::string toJson(const PlanReport& report, int indent = 2);

}  // namespace pdm::api
