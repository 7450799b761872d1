// SPDX-License-Identifier: GPL-3.0-or-later
// pdm::api::plan: the core's planning service (planning/plan_service.h, the pipeline `pdm plan`, the station
// and the decision maker run) behind the public request and report.
#include "pdm/plan.h"

#include <functional>
#include <optional>
#include <stop_token>
#include <utility>

#include "api/api_support.h"
#include "api/scenario_data.h"
#include "pdm/error.h"
#include "planning/plan_service.h"

namespace pdm::api {
namespace {

// Forwards the planner's progress to the request's callback; its false is a stop request of `stop`.
class ProgressAdapter : public ProgressSink {
 public:
  ProgressAdapter(const std::function<bool(const PlanProgress&)>& f, StopCondition stop)
      : f_(f), stop_(std::move(stop)) {}
  void report(const ProgressReport& p) override {
    if (!f_({p.iteration, p.calls, p.legs, p.elapsed_s, p.fraction, p.has_solution, p.best_reward,
             p.best_route}))
      stop_.requestStop();
  }

 private:
  const std::function<bool(const PlanProgress&)>& f_;
  StopCondition stop_;
};

Termination publicTermination(PlanTermination t) {
  switch (t) {
    case PlanTermination::Optimal:
      return Termination::Optimal;
    case PlanTermination::Exhausted:
      return Termination::Exhausted;
    case PlanTermination::TimeLimit:
      return Termination::TimeLimit;
    case PlanTermination::CallLimit:
      return Termination::CallLimit;
    case PlanTermination::LegLimit:
      return Termination::LegLimit;
    case PlanTermination::Cancelled:
      return Termination::Cancelled;
  }
  return Termination::Cancelled;
}

api::PlanStatus publicStatus(pdm::PlanStatus s) {
  switch (s) {
    case pdm::PlanStatus::Optimal:
      return api::PlanStatus::Optimal;
    case pdm::PlanStatus::Feasible:
      return api::PlanStatus::Feasible;
    case pdm::PlanStatus::Infeasible:
      return api::PlanStatus::Infeasible;
    case pdm::PlanStatus::Stopped:
      return api::PlanStatus::Stopped;
  }
  return api::PlanStatus::Stopped;
}

api::Candidate publicCandidate(const pdm::Candidate& c) {
  return {c.route,
          c.feasible,
          c.feasible ? "" : std::string(failureReasonName(c.failure)),
          c.failure_time_s,
          c.reward,
          c.energy_cost,
          c.health_cost,
          c.energy_index_end,
          c.health_index_end,
          c.max_motor_temp_c,
          c.duration_s,
          c.margin,
          c.samples,
          c.failures};
}

// The report's fields from the service's result (the keys of `pdm plan --json`).
void fillResult(const PlanServiceResult& run, PlanReport& out) {
  const PlanResult& r = run.result;
  out.status = publicStatus(r.status);
  out.termination = publicTermination(run.termination);
  out.has_solution = r.has_solution;
  out.route = r.best_route;
  out.reward = r.has_solution ? r.best_reward : 0.0;
  out.visited = run.visited;
  if (r.has_solution) out.best = publicCandidate(r.best);
  for (const pdm::Candidate& c : r.candidates) out.candidates.push_back(publicCandidate(c));  // ranked
  out.calls = r.counters.calls;
  out.calls_unique = r.counters.calls_unique;
  out.legs = r.counters.legs;
  out.legs_uncached = r.counters.legs_uncached;
  out.integrator_steps = r.counters.integrator_steps;
  out.iterations = r.iterations;
  out.wall_s = r.wall_s;
  for (const pdm::AnytimePoint& p : r.history)
    out.history.push_back({p.calls, p.legs, p.elapsed_s, p.best_reward});
  if (out.risk) out.risk->allowed = run.problem->chance->allowed;
  if (out.risk && r.has_solution) {
    out.risk->failures = r.best.failures;
    out.risk->p_failure = static_cast<double>(r.best.failures) / out.risk->samples;
  }
  if (run.eval)
    out.eval =
        EvalSummary{run.eval->samples, *run.eval->failures, *run.eval->p_failure, *run.eval->p_failure_upper};
}

// Risk-aware with `risk`, or by default in a stochastic scenario (docs/formats.md section 4).
void requestChance(const PlanRequest& req, const pdm::Scenario& scenario, int threads,
                   PlanServiceRequest& service, PlanReport& out) {
  if (!req.risk && scenario.simulation.mode != SimulationMode::Stochastic) {
    require(!req.samples, "samples", "only with risk (or a stochastic scenario)");
    return;
  }
  ChanceOptions chance;
  chance.risk = req.risk.value_or(service.uncertainty.risk);
  chance.samples = req.samples.value_or(service.uncertainty.samples);
  chance.threads = threads;
  chance.seed = req.seed.value_or(scenario.simulation.seed);
  require(chance.risk > 0.0 && chance.risk < 1.0, "risk", "must be in (0, 1)");
  require(chance.samples >= 1 && chance.samples <= 1000000, "samples", "must be in [1, 1000000]");
  if (!scenario.uncertainty)
    out.warnings.push_back("the scenario has no uncertainty block: every sample is the deterministic flight");
  service.chance = chance;
  out.risk = RiskSummary{chance.risk, chance.samples, chance.seed, 0, {}, {}};  // allowed: fillResult
}

}  // namespace

// A thin wrapper over the core's planning service (planning/plan_service.h): the public request in, the
// public report out.
PlanReport plan(const PlanRequest& req) {
  req.validate();
  const ScenarioData& data = req.scenario.data();
  const pdm::Scenario& scenario = data.scenario;
  const PlannerRegistry registry = makePlannerRegistry();
  PlanReport out;
  out.planner = resolvePlanner(registry, req.planner);
  PlanServiceRequest service;
  service.planner = out.planner;
  std::optional<std::string> seed;
  if (req.seed) seed = std::to_string(*req.seed);
  service.params = plannerParams(registry, out.planner, seed, req.params);
  service.problem = data.problem();
  service.uncertainty = scenario.uncertainty.value_or(UncertaintySettings{});
  const int threads = threadsOr(req.threads);
  requestChance(req, scenario, threads, service, out);
  service.max_calls = req.max_calls;
  service.max_legs = req.max_legs;
  service.time_limit_s = req.time_limit_s;
  const StopBridge cancel(req.stop, service.stop.control());
  std::optional<ProgressAdapter> progress;
  if (req.progress) progress.emplace(req.progress, service.stop);
  service.progress = progress ? &*progress : nullptr;
  out.eval_requested = req.eval_samples.has_value();
  if (req.eval_samples)
    service.evaluation = PlanEvaluation{*req.eval_samples, scenario.simulation.seed, threads};
  fillResult(runPlan(service), out);
  return out;
}

}  // namespace pdm::api
