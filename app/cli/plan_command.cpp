// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "io/number_text.h"
#include "mission/replanning_problem.h"
#include "parallel/worker_pool.h"
#include "planning/plan_termination.h"
#include "planning/planner_registry.h"
#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty/monte_carlo_predictor.h"
#include "route_export_argument.h"
#include "scenario_argument.h"

namespace pdm::cli {
namespace {

struct PlanArgs {
  std::string scenario;
  std::string planner;
  std::optional<std::string> particles, iterations, seed;
  std::vector<std::string> params;
  std::optional<long> max_calls, max_legs;
  std::optional<double> time_limit_s;
  bool json = false;
  std::string export_path;
  bool list_planners = false;
  std::optional<double> risk;
  std::optional<int> samples, eval_samples, threads;
};

// The risk-aware part of a plan (docs/formats.md#prediction-under-uncertainty-the-command-line): the planning samples and, out of sample, the chosen
// route on the evaluation stream.
struct RiskReport {
  ChanceOptions chance;
  std::optional<PredictionSummary> eval;
};

// A one-line progress display on a terminal's stderr.
class TerminalProgress : public ProgressSink {
 public:
  bool report(const ProgressReport& p) override {
    std::fprintf(stderr, "\r  %ld calls, %ld legs, %.1f s, best reward %s   ", p.calls, p.legs, p.elapsed_s,
                 p.has_solution ? std::to_string(static_cast<long>(p.best_reward)).c_str() : "-");
    return true;
  }
};

int run(const PlanArgs& a) {
  const PlannerRegistry registry = makePlannerRegistry();
  if (a.list_planners) {  // docs/formats.md#command-line: one name per line, for scripts that try every planner
    for (const std::string& n : registry.names()) std::cout << n << "\n";
    return kExitOk;
  }
  if (a.scenario.empty()) {
    std::cerr << "pdm plan: SCENARIO is required\n";
    return kExitBadInput;
  }
  const std::string name = a.planner.empty() ? registry.default_planner : a.planner;
  const PlannerInfo* info = registry.find(name);
  if (!info) {
    std::string known;
    for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
    std::cerr << "pdm plan: --planner: unknown planner '" << name << "' (available: " << known << ")\n";
    return kExitBadInput;
  }
  PlannerParams params = registry.paramsFor(name);
  auto setParam = [&](const std::string& key, const std::string& value, const std::string& flag) -> bool {
    try {
      params.set(key, value);
    } catch (const ConfigurationError& e) {
      std::cerr << "pdm plan: " << flag << ": " << e.what() << " (planner " << name << ")\n";
      return false;
    }
    return true;
  };
  if (a.particles && !setParam("particles", *a.particles, "--particles")) return kExitBadInput;
  if (a.iterations && !setParam("iterations", *a.iterations, "--iterations")) return kExitBadInput;
  // --seed also seeds the uncertainty samples; it is a planner parameter only where one is declared.
  const bool declares_seed = std::any_of(params.specs().begin(), params.specs().end(),
                                         [](const ParamSpec& p) { return p.name == "seed"; });
  if (a.seed && declares_seed && !setParam("seed", *a.seed, "--seed")) return kExitBadInput;
  for (const std::string& p : a.params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "pdm plan: --param: expected NAME=VALUE, got '" << p << "'\n";
      return kExitBadInput;
    }
    if (!setParam(p.substr(0, eq), p.substr(eq + 1), "--param")) return kExitBadInput;
  }

  std::optional<RouteExportOptions> export_options;
  if (!a.export_path.empty()) {
    RouteExportRequest request;
    request.path = a.export_path;
    if (!(export_options = exportOptionsOrReport(request, "plan"))) return kExitBadInput;
  }

  const auto scenario = loadScenarioOrReport(a.scenario, "plan");
  if (!scenario) return kExitBadInput;
  std::shared_ptr<const ReplanningProblem> problem = buildReplanningProblem(*scenario);
  const std::shared_ptr<const ReplanningProblem> nominal = problem;

  // Risk-aware with --risk, or by default in a stochastic scenario (docs/formats.md#uncertainty-wind-and-the-mission-loop-scenario-keys).
  const UncertaintySettings settings = scenario->uncertainty.value_or(UncertaintySettings{});
  std::optional<RiskReport> risk;
  if (a.risk || scenario->simulation.mode == "stochastic") {
    RiskReport rr;
    rr.chance.risk = a.risk.value_or(settings.risk);
    rr.chance.samples = a.samples.value_or(settings.samples);
    rr.chance.threads = a.threads.value_or(WorkerPool::hardwareThreads());
    if (a.seed) {
      try {
        rr.chance.seed = std::stoull(*a.seed);
      } catch (const std::exception&) {
        std::cerr << "pdm plan: --seed: must be a non-negative integer (found '" << *a.seed << "')\n";
        return kExitBadInput;
      }
    } else {
      rr.chance.seed = scenario->simulation.seed;
    }
    if (!(rr.chance.risk > 0.0 && rr.chance.risk < 1.0)) {
      std::cerr << "pdm plan: --risk: must be in (0, 1)\n";
      return kExitBadInput;
    }
    if (rr.chance.samples < 1 || rr.chance.samples > 1000000 || rr.chance.threads < 1) {
      std::cerr << "pdm plan: --samples must be in [1, 1000000] and --threads >= 1\n";
      return kExitBadInput;
    }
    if (!scenario->uncertainty)
      std::cerr << "pdm plan: warning: the scenario has no uncertainty block: every sample is the deterministic "
                   "flight\n";
    problem = chanceConstrainedProblem(problem, settings, rr.chance);
    risk = rr;
  } else if (a.samples) {
    std::cerr << "pdm plan: --samples: only with --risk (or a stochastic scenario)\n";
    return kExitBadInput;
  }
  if (a.eval_samples && (*a.eval_samples < 1 || *a.eval_samples > 1000000)) {
    std::cerr << "pdm plan: --eval-samples: must be in [1, 1000000]\n";
    return kExitBadInput;
  }

  StopCondition stop;
  if (a.max_calls) stop = stop | StopCondition::maxCalls(*a.max_calls);
  if (a.max_legs) stop = stop | StopCondition::maxLegs(*a.max_legs);
  if (a.time_limit_s) stop = stop | StopCondition::after(std::chrono::duration<double>(*a.time_limit_s));

  TerminalProgress terminal;
  const bool show_progress = !a.json && ::isatty(STDERR_FILENO);
  auto planner = registry.create(name, params);
  const PlanResult r = planner->solve(problem, stop, show_progress ? &terminal : nullptr);
  if (show_progress) std::fprintf(stderr, "\n");
  // Out of sample: fresh samples of the evaluation stream, disjoint from the planning ones.
  std::optional<PredictionSummary> eval;
  if (a.eval_samples && r.has_solution) {
    MonteCarloOptions o;
    o.samples = *a.eval_samples;
    o.seed = risk ? risk->chance.seed : scenario->simulation.seed;
    o.stream = SampleStream::Evaluation;
    o.threads = risk ? risk->chance.threads : a.threads.value_or(WorkerPool::hardwareThreads());
    o.risk = risk ? risk->chance.risk : settings.risk;
    eval = predictMonteCarlo(nominal, settings, r.best_route, o).summary;
  }

  nlohmann::json j;
  j["planner"] = name;
  j["status"] = planStatusName(r.status);
  const PlanTermination termination = planTermination(r, stop, false, a.max_calls.has_value());
  j["termination"] = planTerminationName(termination);  // what ended the search (docs/api.md)
  j["route"] = r.best_route;
  j["reward"] = r.has_solution ? r.best_reward : 0.0;
  std::vector<int> visited = problem->start.visited;
  for (int id : r.best_route)
    if (std::find(visited.begin(), visited.end(), id) == visited.end()) visited.push_back(id);
  j["visited"] = r.has_solution ? visited : problem->start.visited;
  j["calls"] = r.counters.calls;
  j["calls_unique"] = r.counters.calls_unique;
  j["legs"] = r.counters.legs;
  j["legs_uncached"] = r.counters.legs_uncached;
  j["integrator_steps"] = r.counters.integrator_steps;
  j["wall_s"] = r.wall_s;
  j["energy_index_end"] = r.has_solution ? nlohmann::json(r.best.energy_index_end) : nlohmann::json(nullptr);
  j["health_index_end"] = r.has_solution ? nlohmann::json(r.best.health_index_end) : nlohmann::json(nullptr);
  if (risk) {
    j["risk"] = risk->chance.risk;
    j["samples"] = risk->chance.samples;
    j["seed"] = risk->chance.seed;
    j["failures"] = r.has_solution ? nlohmann::json(r.best.failures) : nlohmann::json(nullptr);
    j["allowed"] = problem->chance->allowed;
    j["p_failure"] = r.has_solution ? nlohmann::json(static_cast<double>(r.best.failures) / risk->chance.samples)
                                    : nlohmann::json(nullptr);
  }
  if (risk || a.eval_samples) {
    j["eval"] = eval ? nlohmann::json{{"samples", eval->samples},
                                      {"failures", *eval->failures},
                                      {"p_failure", *eval->p_failure},
                                      {"p_failure_upper", *eval->p_failure_upper}}
                     : nlohmann::json(nullptr);
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << name << ": " << planStatusName(r.status);
    if (r.status == PlanStatus::Stopped) std::cout << " (" << planTerminationName(termination) << ")";
    if (r.has_solution) std::cout << ", route " << idListText(r.best_route) << ", reward " << r.best_reward;
    std::cout << "\n  " << r.counters.calls << " simulator calls (" << r.counters.calls_unique
              << " distinct), " << r.counters.legs
              << " legs integrated (the calls alone, without caching: " << r.counters.legs_uncached << "), "
              << r.wall_s << " s\n";
    if (r.has_solution)
      std::cout << "  at landing: energy index " << r.best.energy_index_end << ", health index "
                << r.best.health_index_end << ", highest motor temperature " << r.best.max_motor_temp_c
                << " C, margin " << r.best.margin << "\n";
    if (risk && r.has_solution)
      std::cout << "  in sample: " << r.best.failures << " of " << risk->chance.samples << " planning samples fail"
                << " (allowed at risk " << risk->chance.risk << ": " << problem->chance->allowed << ")\n";
    if (eval)
      std::cout << "  out of sample: " << *eval->failures << " of " << eval->samples << " fail, P(failure) "
                << *eval->p_failure << ", 95 % upper bound " << *eval->p_failure_upper << "\n";
  }
  if (export_options && !r.has_solution)
    std::cerr << "pdm plan: --export: no route gets home (or to a rally point); nothing written\n";
  if (export_options && r.has_solution)
    return exportRoute(*problem, r.best_route, *export_options, a.export_path, "plan",
                       a.json ? std::cerr : std::cout);
  return r.has_solution ? kExitOk : kExitFailed;
}

}  // namespace

void addPlanCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<PlanArgs>();
  auto* sub = app.add_subcommand(
      "plan",
      "Replan the mission after the fault (before take-off when the scenario has none): the route (ids "
      "after the fault, ending at home or at a rally point) with the highest reward that still lands safely; "
      "home's reward counts only at home (docs/formats.md). Exit 0 with a route, "
      "1 when no route lands safely, 2 on bad input.");
  sub->add_option("SCENARIO", args->scenario, "scenario file (pdm-scenario JSON); required unless --list-planners");
  sub->add_flag("--list-planners", args->list_planners, "print the planners' names, one per line, and exit");
  sub->add_option("--planner", args->planner,
                  "planner: bt, bt-safe, pf, exact, ... (default: the registry's)");
  sub->add_option("--particles", args->particles, "shorthand for --param particles=K (PF)");
  sub->add_option("--iterations", args->iterations, "shorthand for --param iterations=D (PF)");
  sub->add_option("--seed", args->seed,
                  "seed of the uncertainty samples (default: simulation.seed) and --param seed=S where the planner has one");
  sub->add_option("--param", args->params, "NAME=VALUE for any parameter the planner declares (repeatable)");
  sub->add_option("--max-calls", args->max_calls, "stop after N simulator calls")->check(CLI::PositiveNumber);
  sub->add_option("--max-legs", args->max_legs, "stop after N integrated legs")->check(CLI::PositiveNumber);
  sub->add_option("--time-limit", args->time_limit_s, "stop after SECONDS of wall time")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--json", args->json, "print exactly one JSON object on stdout");
  sub->add_option("--export", args->export_path,
                  "write the best route to FILE, the format from its extension (as pdm export does)");
  sub->add_option("--risk", args->risk,
                  "plan risk-aware: at most floor(EPS K) of the K planning samples may fail (default in a stochastic "
                  "scenario: uncertainty.risk)");
  sub->add_option("--samples", args->samples, "K, the planning samples (default: uncertainty.samples, 200)");
  sub->add_option("--eval-samples", args->eval_samples,
                  "fly the chosen route on N fresh samples (the evaluation stream) and report P(failure) with its bound");
  sub->add_option("--threads", args->threads,
                  "worker threads of the sampled evaluator (default: the machine's); results do not depend on it");
  sub->callback([&ctx, args] { runGuarded(ctx, "plan", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
