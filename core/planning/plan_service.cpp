// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/plan_service.h"

#include <algorithm>
#include <chrono>

#include "pdm/error.h"
#include "planning/route_score.h"
#include "uncertainty/monte_carlo_predictor.h"

namespace pdm {
namespace {

StopCondition withBudgets(const PlanServiceRequest& req) {
  StopCondition stop = req.stop;
  if (req.max_calls) stop = stop | StopCondition::maxCalls(*req.max_calls);
  if (req.max_legs) stop = stop | StopCondition::maxLegs(*req.max_legs);
  if (req.time_limit_s) stop = stop | StopCondition::after(std::chrono::duration<double>(*req.time_limit_s));
  return stop;
}

std::shared_ptr<const ReplanningProblem> solvedProblem(const PlanServiceRequest& req) {
  if (req.chance && req.chance_samples)
    throw ConfigurationError("plan: chance options or chance samples, not both", "chance");
  if (req.chance) return chanceConstrainedProblem(req.problem, req.uncertainty, *req.chance);
  if (req.chance_samples) {
    auto problem = std::make_shared<ReplanningProblem>(*req.problem);
    problem->chance = req.chance_samples;
    return problem;
  }
  return req.problem;
}

std::vector<int> visitedWith(const ReplanningProblem& problem, const PlanResult& r) {
  std::vector<int> visited = problem.start.visited;
  if (!r.has_solution) return visited;
  for (int id : r.best_route)
    if (std::find(visited.begin(), visited.end(), id) == visited.end()) visited.push_back(id);
  return visited;
}

// Out of sample: fresh samples of the evaluation stream, disjoint from the planning ones.
PredictionSummary evaluateOutOfSample(const PlanServiceRequest& req, const std::vector<int>& route) {
  MonteCarloOptions o;
  o.samples = req.evaluation->samples;
  o.seed = req.chance ? req.chance->seed : req.evaluation->seed;
  o.stream = SampleStream::Evaluation;
  o.threads = req.chance ? req.chance->threads : req.evaluation->threads;
  o.risk = req.chance ? req.chance->risk : req.uncertainty.risk;
  return predictMonteCarlo(req.problem, req.uncertainty, route, o).summary;
}

}  // namespace

std::string resolvePlanner(const PlannerRegistry& registry, const std::string& name) {
  const std::string resolved = name.empty() ? registry.default_planner : name;
  if (registry.find(resolved)) return resolved;
  std::string known;
  for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
  throw ConfigurationError("unknown planner '" + resolved + "' (available: " + known + ")", "planner");
}

bool declaresParam(const PlannerParams& params, const std::string& name) {
  return std::any_of(params.specs().begin(), params.specs().end(),
                     [&](const ParamSpec& p) { return p.name == name; });
}

PlannerParams plannerParams(const PlannerRegistry& registry, const std::string& planner,
                            const std::optional<std::string>& seed,
                            const std::map<std::string, std::string>& values) {
  PlannerParams params = registry.paramsFor(planner);
  if (seed && declaresParam(params, "seed")) params.set("seed", *seed);
  for (const auto& [key, value] : values) params.set(key, value);  // ConfigurationError, where(): key
  return params;
}

void rankCandidates(PlanResult& r) {
  auto& ranked = r.candidates;
  if (!r.has_solution) return;
  auto it =
      std::find_if(ranked.begin(), ranked.end(), [&](const Candidate& c) { return c.route == r.best_route; });
  if (it == ranked.end())
    ranked.insert(ranked.begin(), r.best);
  else
    std::rotate(ranked.begin(), it, it + 1);
  const auto better = [](const Candidate& a, const Candidate& b) {
    return scoreBetter({a.reward, a.failures, a.margin}, {b.reward, b.failures, b.margin}, TieRule::Margin);
  };
  std::stable_sort(ranked.begin() + 1, ranked.end(), better);
}

PlanServiceResult runPlan(const PlanServiceRequest& req) {
  if (!req.problem) throw ConfigurationError("plan: no problem", "problem");
  const PlannerRegistry registry = makePlannerRegistry();
  PlanServiceResult out;
  out.planner = resolvePlanner(registry, req.planner);
  const PlannerParams params = req.params.specs().empty() ? registry.paramsFor(out.planner) : req.params;
  out.problem = solvedProblem(req);
  const StopCondition stop = withBudgets(req);
  auto planner = registry.create(out.planner, params);
  out.result = planner->solve(out.problem, stop, req.progress);
  out.result.planner = out.planner;
  out.termination = planTermination(out.result, stop, req.max_calls.has_value());
  rankCandidates(out.result);
  out.visited = visitedWith(*out.problem, out.result);
  if (req.evaluation && out.result.has_solution) out.eval = evaluateOutOfSample(req, out.result.best_route);
  return out;
}

}  // namespace pdm
