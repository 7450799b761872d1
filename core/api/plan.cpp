// SPDX-License-Identifier: GPL-3.0-or-later
// pdm::api::plan: the pipeline of `pdm plan` (app/cli/plan_command.cpp) behind a request and a report, so
// that every front end can plan through this one function.
#include "pdm/plan.h"

#include <algorithm>
#include <atomic>
#include <chrono>

#include "api/api_support.h"
#include "api/scenario_data.h"
#include "pdm/error.h"
#include "planning/plan_termination.h"
#include "planning/planner_registry.h"
#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty/monte_carlo_predictor.h"

namespace pdm::api {
namespace {

// Forwards the planner's progress to the request's callback; remembers when the callback said stop.
class ProgressAdapter : public ProgressSink {
 public:
  explicit ProgressAdapter(const std::function<bool(const PlanProgress&)>& f) : f_(f) {}
  bool report(const ProgressReport& p) override {
    const bool go_on = f_(
        {p.iteration, p.calls, p.legs, p.elapsed_s, p.fraction, p.has_solution, p.best_reward, p.best_route});
    if (!go_on) stopped_ = true;
    return go_on;
  }
  [[nodiscard]] bool stopped() const { return stopped_; }

 private:
  const std::function<bool(const PlanProgress&)>& f_;
  std::atomic<bool> stopped_{false};
};

PlannerParams plannerParams(const PlannerRegistry& registry, const std::string& name,
                            const PlanRequest& req) {
  PlannerParams params = registry.paramsFor(name);
  const bool declares_seed = std::any_of(params.specs().begin(), params.specs().end(),
                                         [](const ParamSpec& p) { return p.name == "seed"; });
  if (req.seed && declares_seed) params.set("seed", std::to_string(*req.seed));
  for (const auto& [key, value] : req.params) params.set(key, value);  // ConfigurationError, where(): key
  return params;
}

StopCondition stopCondition(const PlanRequest& req) {
  StopCondition stop;
  if (req.max_calls) stop = stop | StopCondition::maxCalls(*req.max_calls);
  if (req.max_legs) stop = stop | StopCondition::maxLegs(*req.max_legs);
  if (req.time_limit_s) stop = stop | StopCondition::after(std::chrono::duration<double>(*req.time_limit_s));
  return stop;
}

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

// The report's fields from the planner's result (the keys of `pdm plan --json`).
void fillResult(const PlanResult& r, const ReplanningProblem& problem, PlanReport& out) {
  out.status = publicStatus(r.status);
  out.has_solution = r.has_solution;
  out.route = r.best_route;
  out.reward = r.has_solution ? r.best_reward : 0.0;
  out.visited = problem.start.visited;
  if (r.has_solution) {
    for (int id : r.best_route)
      if (std::find(out.visited.begin(), out.visited.end(), id) == out.visited.end())
        out.visited.push_back(id);
    out.best = publicCandidate(r.best);
  }
  // Ranked: the planner's answer first (on a tie in reward the core ranks by the energy left, while
  // best_route keeps the first route found), then the others in the core's order.
  std::vector<pdm::Candidate> ranked = r.candidates;
  if (r.has_solution) {
    auto it = std::find_if(ranked.begin(), ranked.end(),
                           [&](const pdm::Candidate& c) { return c.route == r.best_route; });
    if (it == ranked.end())
      ranked.insert(ranked.begin(), r.best);
    else
      std::rotate(ranked.begin(), it, it + 1);
  }
  for (const pdm::Candidate& c : ranked) out.candidates.push_back(publicCandidate(c));
  out.calls = r.counters.calls;
  out.calls_unique = r.counters.calls_unique;
  out.legs = r.counters.legs;
  out.legs_uncached = r.counters.legs_uncached;
  out.integrator_steps = r.counters.integrator_steps;
  out.iterations = r.iterations;
  out.wall_s = r.wall_s;
  for (const pdm::AnytimePoint& p : r.history)
    out.history.push_back({p.calls, p.legs, p.elapsed_s, p.best_reward});
}

}  // namespace

PlanReport plan(const PlanRequest& req) {
  req.validate();
  const ScenarioData& data = req.scenario.data();
  const pdm::Scenario& scenario = data.scenario;
  const PlannerRegistry registry = makePlannerRegistry();
  PlanReport out;
  out.planner = req.planner.empty() ? registry.default_planner : req.planner;
  if (!registry.find(out.planner)) {
    std::string known;
    for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
    throw ConfigurationError("unknown planner '" + out.planner + "' (available: " + known + ")", "planner");
  }
  const PlannerParams params = plannerParams(registry, out.planner, req);

  const std::shared_ptr<const ReplanningProblem> nominal = data.problem();
  std::shared_ptr<const ReplanningProblem> problem = nominal;
  const UncertaintySettings settings = scenario.uncertainty.value_or(UncertaintySettings{});
  const int threads = threadsOr(req.threads);
  if (req.risk || scenario.simulation.mode == "stochastic") {  // docs/formats.md section 4
    ChanceOptions chance;
    chance.risk = req.risk.value_or(settings.risk);
    chance.samples = req.samples.value_or(settings.samples);
    chance.threads = threads;
    chance.seed = req.seed.value_or(scenario.simulation.seed);
    require(chance.risk > 0.0 && chance.risk < 1.0, "risk", "must be in (0, 1)");
    require(chance.samples >= 1 && chance.samples <= 1000000, "samples", "must be in [1, 1000000]");
    if (!scenario.uncertainty)
      out.warnings.push_back(
          "the scenario has no uncertainty block: every sample is the deterministic flight");
    problem = chanceConstrainedProblem(problem, settings, chance);
    out.risk = RiskSummary{chance.risk, chance.samples, chance.seed, problem->chance->allowed, {}, {}};
  } else {
    require(!req.samples, "samples", "only with risk (or a stochastic scenario)");
  }

  const StopCondition stop = stopCondition(req);
  const std::stop_callback cancel(req.stop, [stop] { stop.requestStop(); });
  std::optional<ProgressAdapter> progress;
  if (req.progress) progress.emplace(req.progress);
  auto planner = registry.create(out.planner, params);
  const PlanResult r = planner->solve(problem, stop, progress ? &*progress : nullptr);
  out.termination =
      publicTermination(planTermination(r, stop, progress && progress->stopped(), req.max_calls.has_value()));
  fillResult(r, *problem, out);
  if (out.risk && r.has_solution) {
    out.risk->failures = r.best.failures;
    out.risk->p_failure = static_cast<double>(r.best.failures) / out.risk->samples;
  }

  out.eval_requested = req.eval_samples.has_value();
  if (req.eval_samples && r.has_solution) {  // out of sample: the evaluation stream, disjoint from planning
    MonteCarloOptions o;
    o.samples = *req.eval_samples;
    o.seed = out.risk ? out.risk->seed : scenario.simulation.seed;
    o.stream = SampleStream::Evaluation;
    o.threads = threads;
    o.risk = out.risk ? out.risk->risk : settings.risk;
    const PredictionSummary e = predictMonteCarlo(nominal, settings, r.best_route, o).summary;
    out.eval = EvalSummary{e.samples, *e.failures, *e.p_failure, *e.p_failure_upper};
  }
  return out;
}

}  // namespace pdm::api
