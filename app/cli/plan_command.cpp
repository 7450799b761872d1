// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "io/number_text.h"
#include "mission/replanning_problem.h"
#include "planning/planner_registry.h"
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
  if (a.list_planners) {  // FORMATS.md section 3: one name per line, for scripts that try every planner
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
    if (auto error = params.set(key, value)) {
      std::cerr << "pdm plan: " << flag << ": " << *error << " (planner " << name << ")\n";
      return false;
    }
    return true;
  };
  if (a.particles && !setParam("particles", *a.particles, "--particles")) return kExitBadInput;
  if (a.iterations && !setParam("iterations", *a.iterations, "--iterations")) return kExitBadInput;
  if (a.seed && !setParam("seed", *a.seed, "--seed")) return kExitBadInput;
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
  const auto problem = buildReplanningProblem(*scenario);

  StopCondition stop;
  if (a.max_calls) stop = stop | StopCondition::maxCalls(*a.max_calls);
  if (a.max_legs) stop = stop | StopCondition::maxLegs(*a.max_legs);
  if (a.time_limit_s) stop = stop | StopCondition::after(std::chrono::duration<double>(*a.time_limit_s));

  TerminalProgress terminal;
  const bool show_progress = !a.json && ::isatty(STDERR_FILENO);
  auto planner = registry.create(name, params);
  const PlanResult r = planner->solve(problem, stop, show_progress ? &terminal : nullptr);
  if (show_progress) std::fprintf(stderr, "\n");

  nlohmann::json j;
  j["planner"] = name;
  j["status"] = planStatusName(r.status);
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
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << name << ": " << planStatusName(r.status);
    if (r.has_solution) std::cout << ", route " << idListText(r.best_route) << ", reward " << r.best_reward;
    std::cout << "\n  " << r.counters.calls << " simulator calls (" << r.counters.calls_unique
              << " distinct), " << r.counters.legs
              << " legs integrated (the calls alone, without caching: " << r.counters.legs_uncached << "), "
              << r.wall_s << " s\n";
    if (r.has_solution)
      std::cout << "  at landing: energy index " << r.best.energy_index_end << ", health index "
                << r.best.health_index_end << ", highest motor temperature " << r.best.max_motor_temp_c
                << " C\n";
  }
  if (export_options && !r.has_solution)
    std::cerr << "pdm plan: --export: no route gets home; nothing written\n";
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
      "after the fault, ending at home) with the highest reward that still gets home. Exit 0 with a route, "
      "1 when no route gets home, 2 on bad input.");
  sub->add_option("SCENARIO", args->scenario, "scenario file (pdm-scenario JSON); required unless --list-planners");
  sub->add_flag("--list-planners", args->list_planners, "print the planners' names, one per line, and exit");
  sub->add_option("--planner", args->planner,
                  "planner: bt, bt-safe, pf, exact, ... (default: the registry's)");
  sub->add_option("--particles", args->particles, "shorthand for --param particles=K (PF)");
  sub->add_option("--iterations", args->iterations, "shorthand for --param iterations=D (PF)");
  sub->add_option("--seed", args->seed, "shorthand for --param seed=S");
  sub->add_option("--param", args->params, "NAME=VALUE for any parameter the planner declares (repeatable)");
  sub->add_option("--max-calls", args->max_calls, "stop after N simulator calls")->check(CLI::PositiveNumber);
  sub->add_option("--max-legs", args->max_legs, "stop after N integrated legs")->check(CLI::PositiveNumber);
  sub->add_option("--time-limit", args->time_limit_s, "stop after SECONDS of wall time")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--json", args->json, "print exactly one JSON object on stdout");
  sub->add_option("--export", args->export_path,
                  "write the best route to FILE, the format from its extension (as pdm export does)");
  sub->callback([&ctx, args] { runGuarded(ctx, "plan", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
