// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_command.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "bench_battery_command.h"
#include "bench_fences_command.h"
#include "bench_figures.h"
#include "bench_large_command.h"
#include "bench_latency_command.h"
#include "bench_loop_command.h"
#include "bench_op_command.h"
#include "bench_preflight_command.h"
#include "bench_risk_command.h"
#include "bench_runner.h"
#include "io/scenario_io.h"
#include "paper_benchmark.h"
#include "scenario_argument.h"

namespace pdm::cli {
namespace {

struct BenchArgs {
  int runs = 30;
  std::string out = "bench-out";
  int threads = 0;
  std::string scenarios = PDM_SOURCE_DIR "/scenarios";
};

int run(const BenchArgs& a) {
  if (a.runs < 1 || a.runs > 1000) {
    std::cerr << "pdm bench: --runs must be in [1, 1000]\n";
    return kExitBadInput;
  }
  const PlannerRegistry registry = makePlannerRegistry();
  PaperBenchmark bench;
  std::vector<std::shared_ptr<const ReplanningProblem>> problems;
  for (int k = 7; k <= 10; ++k) {
    const std::string name = "paper-" + std::string(k < 10 ? "0" : "") + std::to_string(k) + "wp";
    const auto scenario = loadScenarioOrReport(a.scenarios + "/" + name + ".json", "bench");
    if (!scenario) return kExitBadInput;
    bench.scenario_names.push_back(name);
    bench.waypoint_counts.push_back(static_cast<int>(scenario->waypoints.size()));
    problems.push_back(buildReplanningProblem(*scenario));
  }
  std::vector<BenchmarkJob> jobs;
  for (int i = 0; i < 4; ++i) jobs.push_back({i, "bt", 0, 0});
  if (registry.find("pf"))
    for (int k : kPaperParticleCounts)
      for (int i = 0; i < 4; ++i)
        for (int s = 1; s <= a.runs; ++s) jobs.push_back({i, "pf", k, s});
  // Anytime curves on the 10-waypoint scenario: the heuristic and the exact search, once each.
  std::vector<BenchmarkJob> anytime_jobs;
  for (const char* p : {"beam", "exact", "bt-safe"})
    if (registry.find(p)) anytime_jobs.push_back({3, p, 0, 0});
  jobs.insert(jobs.end(), anytime_jobs.begin(), anytime_jobs.end());

  const int threads = benchThreads(a.threads);
  std::fprintf(stderr, "pdm bench paper: %zu runs on %d threads\n", jobs.size(), threads);
  std::vector<BenchmarkRun> runs = runAll(jobs, problems, registry, threads);
  for (const BenchmarkRun& r : runs)
    if (r.job.planner == "bt" || r.job.planner == "pf") bench.runs.push_back(r);

  auto tables = openBenchTables(a.out, "paper_tables");
  if (!tables) return kExitBadInput;
  auto& [md, csv] = *tables;
  writePaperTablesMarkdown(bench, md);
  writePaperTablesCsv(bench, csv);
  writePaperTablesMarkdown(bench, std::cout);

  // Anytime curves: PF per K averaged over its runs, the others as run.
  std::vector<AnytimeCurve> curves;
  for (int k : kPaperParticleCounts) {
    const auto pf = bench.pf(3, k);
    if (!pf.empty()) curves.push_back(meanCurve("PF K=" + std::to_string(k) + " (mean of runs)", pf));
  }
  for (const BenchmarkRun& r : runs)
    if (r.job.planner != "bt" && r.job.planner != "pf") curves.push_back(meanCurve(r.job.planner, {&r}));
  std::ofstream any(a.out + "/anytime_paper-10wp.csv");
  writeAnytimeCsv(curves, any);

  std::string error;
  if (figuresAvailable()) {
    if (!drawPaperFigures(bench, a.out, &error) ||
        !drawAnytimeFigure(curves, "Anytime: paper-10wp", a.out + "/anytime_paper-10wp.png", &error)) {
      std::cerr << "pdm bench: " << error << "\n";
      return kExitFailed;
    }
  } else {
    std::cerr << "pdm bench: no figures: " << (drawPaperFigures(bench, a.out, &error), error) << "\n";
  }
  std::cerr << "pdm bench: wrote " << a.out << "/paper_tables.{md,csv}, anytime_paper-10wp.csv"
            << (figuresAvailable() ? ", figure4_reward.png, figure5_calls.png, anytime_paper-10wp.png" : "")
            << "\n";
  return kExitOk;
}

}  // namespace

void addBenchCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<BenchArgs>();
  auto* bench = app.add_subcommand("bench", "Benchmarks of the planners");
  bench->require_subcommand(1);
  auto* paper = bench->add_subcommand(
      "paper",
      "The paper's benchmark: BT once and PF (K = 10, 20, 30) --runs seeded times on paper-07..10; prints "
      "and "
      "writes Tables 2-5 with the paper's figures beside ours, Figures 4-5 and anytime curves as PNG");
  paper->add_option("--runs", args->runs, "seeded PF runs per scenario and K (the paper: 30)")
      ->capture_default_str();
  paper->add_option("--out", args->out, "directory for the tables and figures")->capture_default_str();
  paper->add_option("--threads", args->threads, "worker threads (default: all cores)");
  paper->add_option("--scenarios", args->scenarios, "directory holding paper-07wp.json .. paper-10wp.json")
      ->capture_default_str();
  paper->callback([&ctx, args] { runGuarded(ctx, "bench", [&] { return run(*args); }); });
  addBenchLargeCommand(*bench, ctx);
  addBenchRiskCommand(*bench, ctx);
  addBenchPreflightCommand(*bench, ctx);
  addBenchLoopCommand(*bench, ctx);
  addBenchBatteryCommand(*bench, ctx);
  addBenchFencesCommand(*bench, ctx);
  addBenchOpCommand(*bench, ctx);
  addBenchLatencyCommand(*bench, ctx);
}

}  // namespace pdm::cli
