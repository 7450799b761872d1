// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_latency_command.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>

#include "bench_latency_costs.h"
#include "bench_runner.h"
#include "io/number_text.h"
#include "io/scenario_generator.h"
#include "planning/planner_registry.h"
#include "scenario_argument.h"
#include "uncertainty/chance_constrained_problem.h"

namespace pdm::cli {
namespace {

struct LatencyArgs {
  std::string out = "bench-out";
  int threads = 2;
  int samples = 100;
  double risk = 0.05;
  double time_limit_s = 60.0;
  std::string scenarios = PDM_SOURCE_DIR "/scenarios";
  std::vector<std::string> names = {"paper-10wp", "random-15wp-s1", "random-20wp-s1", "random-25wp-s1"};
  std::vector<int> generated = {2, 3};  // seeds of generated 20-waypoint scenarios
  std::vector<std::string> planners = {"beam", "exact"};
};

// One planner run: today's path or the new one.
struct Run {
  PlanStatus status = PlanStatus::Infeasible;
  bool has_route = false;
  std::vector<int> route;
  double reward = 0.0;
  int failures = 0;
  long legs = 0;
  double wall_s = 0.0, cpu_s = 0.0;
};

struct LatencyRow {
  std::string scenario;
  int waypoints = 0;
  std::string planner;
  Run today, fresh;
};

// Flies the replanning the decision maker makes at the fault: the planning samples drawn, then the planner,
// both in the time.
Run replan(const PlannerRegistry& registry, const std::string& planner,
           const std::shared_ptr<const ReplanningProblem>& nominal, const UncertaintySettings& u,
           std::uint64_t seed, const LatencyArgs& a, bool reference) {
  const CpuWallClock clock;
  ChanceOptions c;
  c.samples = a.samples;
  c.risk = a.risk;
  c.seed = seed;
  c.threads = a.threads;
  c.reference = reference;
  const auto problem = chanceConstrainedProblem(nominal, u, c);
  const PlanResult r =
      registry.create(planner, registry.paramsFor(planner))
          ->solve(problem, StopCondition::after(std::chrono::duration<double>(a.time_limit_s)), nullptr);
  Run run;
  run.wall_s = clock.wallSeconds();
  run.cpu_s = clock.cpuSeconds();
  run.status = r.status;
  run.has_route = r.has_solution;
  run.route = r.best_route;
  run.reward = r.has_solution ? r.best_reward : 0.0;
  run.failures = r.best.failures;
  run.legs = r.counters.legs;
  return run;
}

std::string routeText(const Run& r) {
  return r.has_route ? idListText(r.route) : "none";
}

void writeReplanning(const std::vector<LatencyRow>& rows, const LatencyArgs& a, std::ostream& md) {
  md << "## Replanning after the fault (risk " << shortestNumber(a.risk) << ", " << a.samples
     << " planning samples, " << a.threads << " threads, time limit " << shortestNumber(a.time_limit_s)
     << " s)\n\n"
     << "| scenario | N | planner | today: status | route | R | fails | legs | wall s | CPU s | new: status "
        "| "
        "route | R | fails | legs | wall s | CPU s | wall today / new | CPU today / new |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto cells = [&](const Run& r) {
    md << planStatusName(r.status) << " | " << routeText(r) << " | " << shortestNumber(r.reward) << " | "
       << r.failures << " | " << r.legs << " | " << tableNumber(r.wall_s) << " | " << tableNumber(r.cpu_s)
       << " | ";
  };
  for (const LatencyRow& r : rows) {
    md << "| " << r.scenario << " | " << r.waypoints << " | " << r.planner << " | ";
    cells(r.today);
    cells(r.fresh);
    md << tableNumber(r.today.wall_s / r.fresh.wall_s) << " | " << tableNumber(r.today.cpu_s / r.fresh.cpu_s)
       << " |\n";
  }
  md << "\n";
}

void writeReplanningCsv(const std::vector<LatencyRow>& rows, std::ostream& csv) {
  csv << "table,scenario,waypoints,planner,path,status,route,reward,failures,legs,wall_s,cpu_s\n";
  for (const LatencyRow& r : rows)
    for (const auto& [path, run] : {std::pair{"today", &r.today}, std::pair{"new", &r.fresh}})
      csv << "replanning," << r.scenario << ',' << r.waypoints << ',' << r.planner << ',' << path << ','
          << planStatusName(run->status) << ',' << idListText(run->route, " ") << ','
          << shortestNumber(run->reward) << ',' << run->failures << ',' << run->legs << ','
          << shortestNumber(run->wall_s) << ',' << shortestNumber(run->cpu_s) << '\n';
}

// The bundled scenarios and the generated ones, each with the preset's uncertainty and wind.
std::optional<std::vector<std::pair<std::string, Scenario>>> scenarios(const LatencyArgs& a,
                                                                       const Scenario& preset) {
  std::vector<std::pair<std::string, Scenario>> out;
  for (const std::string& name : a.names) {
    auto sc = loadScenarioOrReport(a.scenarios + "/" + name + ".json", "bench latency");
    if (!sc) return std::nullopt;
    out.emplace_back(name, *sc);
  }
  for (int seed : a.generated) {
    if (seed <= 0) continue;  // --generated 0: none
    GeneratorOptions g;
    g.waypoints = 20;
    g.seed = static_cast<std::uint64_t>(seed);
    out.emplace_back("generated-20wp-s" + std::to_string(seed), generateScenario(g));
  }
  for (auto& [name, sc] : out) {
    sc.environment = preset.environment;
    sc.uncertainty = preset.uncertainty;
    sc.simulation.mode = SimulationMode::Stochastic;
  }
  return out;
}

int run(const LatencyArgs& a) {
  if (a.samples < 1 || a.samples > 10000 || !(a.risk > 0.0 && a.risk < 1.0) || !(a.time_limit_s > 0.0) ||
      a.threads < 0) {
    std::cerr << "pdm bench latency: --samples in [1, 10000], --risk in (0, 1), --time-limit > 0\n";
    return kExitBadInput;
  }
  const auto preset = loadScenarioOrReport(a.scenarios + "/paper-10wp-uncertain.json", "bench latency");
  if (!preset) return kExitBadInput;
  auto tables = openBenchTables(a.out, "latency_tables");
  if (!tables) return kExitBadInput;
  LatencyArgs args = a;
  args.threads = benchThreads(a.threads);
  const auto list = scenarios(args, *preset);
  if (!list) return kExitBadInput;
  const PlannerRegistry registry = makePlannerRegistry();
  for (const std::string& p : args.planners)
    if (!registry.find(p)) {
      std::cerr << "pdm bench latency: unknown planner '" << p << "'\n";
      return kExitBadInput;
    }

  std::vector<LatencyRow> rows;
  for (const auto& [name, sc] : *list) {
    const auto nominal = buildReplanningProblem(sc);
    for (const std::string& planner : args.planners) {
      LatencyRow row;
      row.scenario = name;
      row.waypoints = static_cast<int>(sc.waypoints.size());
      row.planner = planner;
      std::fprintf(stderr, "pdm bench latency: %s %s, today's path\n", name.c_str(), planner.c_str());
      row.today = replan(registry, planner, nominal, *sc.uncertainty, sc.simulation.seed, args, true);
      std::fprintf(stderr, "pdm bench latency: %s %s, the new path\n", name.c_str(), planner.c_str());
      row.fresh = replan(registry, planner, nominal, *sc.uncertainty, sc.simulation.seed, args, false);
      rows.push_back(std::move(row));
      writeReplanning({rows.back()}, args, std::cerr);
    }
  }
  std::fprintf(stderr, "pdm bench latency: the cost per sample and per leg\n");
  const std::vector<SampleCostRow> samples = measureSampleCosts(*preset);
  const std::vector<LegCostRow> legs = measureLegCosts(*preset);

  auto& [md, csv] = *tables;
  for (std::ostream* o : {static_cast<std::ostream*>(&md), static_cast<std::ostream*>(&std::cout)}) {
    *o << "# Decisions within the latency (`pdm bench latency`)\n\n"
       << "Today's path: the evaluation and the simulator's numerics as before issue 21 (every sample of "
          "every path, bounds one sample after another, the reference turn scan, a restart per noise cell); "
          "the new path: early rejection, bounds on the worker pool, the Newton turn solver, noise in closed "
          "form, the RODAS3 integrator with its step up to 20 s on the planning samples (docs/uncertainty.md "
          "section 5). "
          "The same samples for both.\n\n";
    writeReplanning(rows, args, *o);
    writeSampleCosts(samples, *o);
    writeLegCosts(legs, *o);
  }
  writeReplanningCsv(rows, csv);
  std::ofstream costs(a.out + "/latency_costs.csv");
  writeCostsCsv(samples, legs, costs);
  if (!costs) {
    std::cerr << "pdm bench latency: cannot write " << a.out << "/latency_costs.csv\n";
    return kExitFailed;
  }
  std::cerr << "pdm bench latency: wrote " << a.out << "/latency_tables.{md,csv}, latency_costs.csv\n";
  return kExitOk;
}

}  // namespace

void addBenchLatencyCommand(CLI::App& bench, CommandContext& ctx) {
  auto args = std::make_shared<LatencyArgs>();
  auto* sub = bench.add_subcommand(
      "latency",
      "Whether risk-aware replanning fits the decision maker's latency: beam and exact at risk 0.05 on 100 "
      "planning samples on paper-10, random-15/20/25 and generated 20-waypoint scenarios with the "
      "uncertainty "
      "preset, today's path against the new one in the same run (wall and CPU time, route, reward, "
      "failures); the cost of gusts and process noise per sample; the simulator per leg");
  sub->add_option("--out", args->out, "directory for latency_tables.md / .csv")->capture_default_str();
  sub->add_option("--threads", args->threads, "worker threads of the sampled evaluator (0: all cores)")
      ->capture_default_str();
  sub->add_option("--samples", args->samples, "K, the planning samples")->capture_default_str();
  sub->add_option("--risk", args->risk, "the allowed probability of failure")->capture_default_str();
  sub->add_option("--time-limit", args->time_limit_s, "per planner run, seconds")->capture_default_str();
  sub->add_option("--scenarios", args->scenarios, "directory of the bundled scenarios")
      ->capture_default_str();
  sub->add_option("--scenario", args->names, "a bundled scenario's name (repeatable)")->capture_default_str();
  sub->add_option("--generated", args->generated,
                  "seeds of generated 20-waypoint scenarios (repeatable; 0: none)")
      ->capture_default_str();
  sub->add_option("--planner", args->planners, "planners to measure (repeatable)")->capture_default_str();
  sub->callback([&ctx, args] { runGuarded(ctx, "bench", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
