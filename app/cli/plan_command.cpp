// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "io/number_text.h"
#include "mission/replanning_problem.h"
#include "number_checks.h"
#include "parallel/worker_pool.h"
#include "pdm/error.h"
#include "planning/plan_service.h"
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

// What `pdm plan` read from its arguments and its scenario: the service's request and what to write.
struct PlanInputs {
  PlanServiceRequest request;
  std::optional<RouteExportOptions> export_options;
};

// A one-line progress display on a terminal's stderr.
class TerminalProgress : public ProgressSink {
 public:
  void report(const ProgressReport& p) override {
    std::fprintf(stderr, "\r  %ld calls, %ld legs, %.1f s, best reward %s   ", p.calls, p.legs, p.elapsed_s,
                 p.has_solution ? std::to_string(static_cast<long>(p.best_reward)).c_str() : "-");
  }
};

// The planner's name and parameters from --planner, --particles, --iterations, --seed and --param; false
// after printing what is wrong, naming the flag.
bool readPlanner(const PlanArgs& a, const PlannerRegistry& registry, PlanServiceRequest& out) {
  try {
    out.planner = resolvePlanner(registry, a.planner);
  } catch (const ConfigurationError& e) {
    std::cerr << "pdm plan: --planner: " << e.what() << "\n";
    return false;
  }
  const std::string& name = out.planner;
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
  if (a.particles && !setParam("particles", *a.particles, "--particles")) return false;
  if (a.iterations && !setParam("iterations", *a.iterations, "--iterations")) return false;
  // --seed also seeds the uncertainty samples; it is a planner parameter only where one is declared.
  if (a.seed && declaresParam(params, "seed") && !setParam("seed", *a.seed, "--seed")) return false;
  // --threads is also the planner's own thread count where it has one (alns, lns, ...); --param overrides.
  if (a.threads && declaresParam(params, "threads") &&
      !setParam("threads", std::to_string(*a.threads), "--threads"))
    return false;
  for (const std::string& p : a.params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "pdm plan: --param: expected NAME=VALUE, got '" << p << "'\n";
      return false;
    }
    if (!setParam(p.substr(0, eq), p.substr(eq + 1), "--param")) return false;
  }
  out.params = std::move(params);
  return true;
}

// Risk-aware with --risk, or by default in a stochastic scenario
// (docs/formats.md#uncertainty-wind-and-the-mission-loop-scenario-keys): the chance options; then the
// out-of-sample evaluation of --eval-samples. False after printing what is wrong.
bool readRisk(const PlanArgs& a, const Scenario& scenario, PlanServiceRequest& out) {
  out.uncertainty = scenario.uncertainty.value_or(UncertaintySettings{});
  if (a.risk || scenario.simulation.mode == SimulationMode::Stochastic) {
    ChanceOptions chance;
    chance.risk = a.risk.value_or(out.uncertainty.risk);
    chance.samples = a.samples.value_or(out.uncertainty.samples);
    chance.threads = a.threads.value_or(WorkerPool::hardwareThreads());
    chance.seed = scenario.simulation.seed;
    if (a.seed) {
      try {
        chance.seed = std::stoull(*a.seed);
      } catch (const std::exception&) {
        std::cerr << "pdm plan: --seed: must be a non-negative integer (found '" << *a.seed << "')\n";
        return false;
      }
    }
    if (!(chance.risk > 0.0 && chance.risk < 1.0)) {
      std::cerr << "pdm plan: --risk: must be in (0, 1)\n";
      return false;
    }
    if (chance.samples < 1 || chance.samples > 1000000 || chance.threads < 1) {
      std::cerr << "pdm plan: --samples must be in [1, 1000000] and --threads >= 1\n";
      return false;
    }
    if (!scenario.uncertainty)
      std::cerr
          << "pdm plan: warning: the scenario has no uncertainty block: every sample is the deterministic "
             "flight\n";
    out.chance = chance;
  } else if (a.samples) {
    std::cerr << "pdm plan: --samples: only with --risk (or a stochastic scenario)\n";
    return false;
  }
  if (a.eval_samples) {
    if (*a.eval_samples < 1 || *a.eval_samples > 1000000) {
      std::cerr << "pdm plan: --eval-samples: must be in [1, 1000000]\n";
      return false;
    }
    out.evaluation = PlanEvaluation{*a.eval_samples, scenario.simulation.seed,
                                    a.threads.value_or(WorkerPool::hardwareThreads())};
  }
  return true;
}

// Reading: the arguments and the scenario into the service's request; nullopt after printing why not.
std::optional<PlanInputs> readInputs(const PlanArgs& a, const PlannerRegistry& registry) {
  if (a.scenario.empty()) {
    std::cerr << "pdm plan: SCENARIO is required\n";
    return std::nullopt;
  }
  PlanInputs in;
  if (!readPlanner(a, registry, in.request)) return std::nullopt;
  if (!a.export_path.empty()) {
    RouteExportRequest request;
    request.path = a.export_path;
    if (!(in.export_options = exportOptionsOrReport(request, "plan"))) return std::nullopt;
  }
  const auto scenario = loadScenarioOrReport(a.scenario, "plan");
  if (!scenario) return std::nullopt;
  in.request.problem = buildReplanningProblem(*scenario);
  if (!readRisk(a, *scenario, in.request)) return std::nullopt;
  in.request.max_calls = a.max_calls;
  in.request.max_legs = a.max_legs;
  in.request.time_limit_s = a.time_limit_s;
  return in;
}

// The object `pdm plan --json` prints (its keys: docs/formats.md).
nlohmann::json planJson(const PlanServiceRequest& req, const PlanServiceResult& run) {
  const PlanResult& r = run.result;
  nlohmann::json j;
  j["planner"] = run.planner;
  j["status"] = planStatusName(r.status);
  j["termination"] = planTerminationName(run.termination);  // what ended the search (docs/api.md)
  j["route"] = r.best_route;
  j["reward"] = r.has_solution ? r.best_reward : 0.0;
  j["visited"] = run.visited;
  j["calls"] = r.counters.calls;
  j["calls_unique"] = r.counters.calls_unique;
  j["legs"] = r.counters.legs;
  j["legs_uncached"] = r.counters.legs_uncached;
  j["integrator_steps"] = r.counters.integrator_steps;
  j["wall_s"] = r.wall_s;
  j["energy_index_end"] = r.has_solution ? nlohmann::json(r.best.energy_index_end) : nlohmann::json(nullptr);
  j["health_index_end"] = r.has_solution ? nlohmann::json(r.best.health_index_end) : nlohmann::json(nullptr);
  if (req.chance) {
    j["risk"] = req.chance->risk;
    j["samples"] = req.chance->samples;
    j["seed"] = req.chance->seed;
    j["failures"] = r.has_solution ? nlohmann::json(r.best.failures) : nlohmann::json(nullptr);
    j["allowed"] = run.problem->chance->allowed;
    j["p_failure"] = r.has_solution
                         ? nlohmann::json(static_cast<double>(r.best.failures) / req.chance->samples)
                         : nlohmann::json(nullptr);
  }
  if (req.chance || req.evaluation) {
    const auto& eval = run.eval;
    j["eval"] = eval ? nlohmann::json{{"samples", eval->samples},
                                      {"failures", *eval->failures},
                                      {"p_failure", *eval->p_failure},
                                      {"p_failure_upper", *eval->p_failure_upper}}
                     : nlohmann::json(nullptr);
  }
  return j;
}

// The few lines `pdm plan` prints without --json.
void printPlanText(const PlanServiceRequest& req, const PlanServiceResult& run) {
  const PlanResult& r = run.result;
  std::cout << run.planner << ": " << planStatusName(r.status);
  if (r.status == PlanStatus::Stopped) std::cout << " (" << planTerminationName(run.termination) << ")";
  if (r.has_solution) std::cout << ", route " << idListText(r.best_route) << ", reward " << r.best_reward;
  std::cout << "\n  " << r.counters.calls << " simulator calls (" << r.counters.calls_unique << " distinct), "
            << r.counters.legs
            << " legs integrated (the calls alone, without caching: " << r.counters.legs_uncached << "), "
            << r.wall_s << " s\n";
  // A kinematic point has no battery or motors: its end is the length flown against the budget.
  if (r.has_solution && run.problem->scenario.kinematic)
    std::cout << "  at the end: length " << r.best.duration_s << " of the budget "
              << run.problem->scenario.kinematic->budget << "\n";
  else if (r.has_solution)
    std::cout << "  at landing: energy index " << r.best.energy_index_end << ", health index "
              << r.best.health_index_end << ", highest motor temperature " << r.best.max_motor_temp_c
              << " C, margin " << r.best.margin << "\n";
  if (req.chance && r.has_solution)
    std::cout << "  in sample: " << r.best.failures << " of " << req.chance->samples
              << " planning samples fail"
              << " (allowed at risk " << req.chance->risk << ": " << run.problem->chance->allowed << ")\n";
  if (const auto& eval = run.eval)
    std::cout << "  out of sample: " << *eval->failures << " of " << eval->samples << " fail, P(failure) "
              << *eval->p_failure << ", 95 % upper bound " << *eval->p_failure_upper << "\n";
}

// Writing: the report on stdout and the route to --export; the exit code.
int writeOutputs(const PlanArgs& a, const PlanInputs& in, const PlanServiceResult& run) {
  if (a.json)
    std::cout << planJson(in.request, run).dump(2) << "\n";
  else
    printPlanText(in.request, run);
  const bool solved = run.result.has_solution;
  if (in.export_options && !solved)
    std::cerr << "pdm plan: --export: no route gets home (or to a rally point); nothing written\n";
  if (in.export_options && solved)
    return exportRoute(*run.problem, run.result.best_route, *in.export_options, a.export_path, "plan",
                       a.json ? std::cerr : std::cout);
  return solved ? kExitOk : kExitFailed;
}

int run(const PlanArgs& a) {
  const PlannerRegistry registry = makePlannerRegistry();
  if (a.list_planners) {  // docs/formats.md#command-line: one name per line, for scripts that try every
                          // planner
    for (const std::string& n : registry.names()) std::cout << n << "\n";
    return kExitOk;
  }
  std::optional<PlanInputs> in = readInputs(a, registry);
  if (!in) return kExitBadInput;
  // Doing: the core's planning service, the one pipeline every front end runs.
  TerminalProgress terminal;
  const bool show_progress = !a.json && ::isatty(STDERR_FILENO);
  if (show_progress) in->request.progress = &terminal;
  const PlanServiceResult result = runPlan(in->request);
  if (show_progress) std::fprintf(stderr, "\n");
  return writeOutputs(a, *in, result);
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
  sub->add_option("SCENARIO", args->scenario,
                  "scenario file (pdm-scenario JSON); required unless --list-planners");
  sub->add_flag("--list-planners", args->list_planners, "print the planners' names, one per line, and exit");
  sub->add_option("--planner", args->planner,
                  "planner: bt, bt-safe, pf, exact, ... (default: the registry's)");
  sub->add_option("--particles", args->particles, "shorthand for --param particles=K (PF)");
  sub->add_option("--iterations", args->iterations, "shorthand for --param iterations=D (PF)");
  sub->add_option("--seed", args->seed,
                  "seed of the uncertainty samples (default: simulation.seed) and --param seed=S where the "
                  "planner has one");
  sub->add_option("--param", args->params, "NAME=VALUE for any parameter the planner declares (repeatable)");
  sub->add_option("--max-calls", args->max_calls, "stop after N simulator calls")->check(positiveNumber());
  sub->add_option("--max-legs", args->max_legs, "stop after N integrated legs")->check(positiveNumber());
  sub->add_option("--time-limit", args->time_limit_s, "stop after SECONDS of wall time")
      ->check(positiveNumber());
  sub->add_flag("--json", args->json, "print exactly one JSON object on stdout");
  sub->add_option("--export", args->export_path,
                  "write the best route to FILE, the format from its extension (as pdm export does)");
  sub->add_option(
      "--risk", args->risk,
      "plan risk-aware: at most floor(EPS K) of the K planning samples may fail (default in a stochastic "
      "scenario: uncertainty.risk)");
  sub->add_option("--samples", args->samples, "K, the planning samples (default: uncertainty.samples, 200)");
  sub->add_option(
      "--eval-samples", args->eval_samples,
      "fly the chosen route on N fresh samples (the evaluation stream) and report P(failure) with its bound");
  sub->add_option(
      "--threads", args->threads,
      "worker threads of the sampled evaluator and of the planner where it has a threads parameter "
      "(default: the machine's); results do not depend on it");
  sub->callback([&ctx, args] { runGuarded(ctx, "plan", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
