// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_command.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include <unistd.h>

#include "bench_figures.h"
#include "io/scenario_io.h"
#include "planning/paper_benchmark.h"
#include "scenario_argument.h"

namespace pdm::cli {
namespace {

struct BenchArgs {
  int runs = 30;
  std::string out = "bench-out";
  int threads = 0;
  std::string scenarios = PDM_SOURCE_DIR "/scenarios";
};

// Runs the jobs on `threads` workers (app-level threads; each planner run is single-threaded), with a
// progress line on stderr. Results come back in job order, so the tables do not depend on timing.
std::vector<BenchmarkRun> runAll(const std::vector<BenchmarkJob>& jobs,
                                 const std::vector<std::shared_ptr<const ReplanningProblem>>& problems,
                                 const PlannerRegistry& registry, int threads) {
  std::vector<BenchmarkRun> runs(jobs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex print;
  const bool terminal = ::isatty(STDERR_FILENO);
  auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      runs[i] = runBenchmark(jobs[i], problems[jobs[i].scenario], registry);
      const std::size_t d = ++done;
      // A live line on a terminal; in a log, a line per tenth.
      if (!terminal && d % std::max<std::size_t>(1, jobs.size() / 10) != 0 && d != jobs.size()) continue;
      std::lock_guard lock(print);
      std::fprintf(stderr, terminal ? "\r  bench: %zu/%zu runs" : "  bench: %zu/%zu runs\n", d, jobs.size());
      std::fflush(stderr);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (terminal) std::fprintf(stderr, "\n");
  return runs;
}

// Best reward against legs integrated, as a step function sampled on the legs where any run improved,
// averaged over runs (a run that has not found a route yet counts as 0).
AnytimeCurve meanCurve(const std::string& label, const std::vector<const BenchmarkRun*>& runs) {
  AnytimeCurve c;
  c.label = label;
  std::vector<double> grid;
  for (const auto* r : runs)
    for (const AnytimePoint& p : r->history) grid.push_back(static_cast<double>(p.legs));
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  for (double legs : grid) {
    double sum = 0.0;
    for (const auto* r : runs) {
      double best = 0.0;
      for (const AnytimePoint& p : r->history)
        if (p.legs <= legs) best = p.best_reward;
      sum += best;
    }
    c.legs.push_back(legs);
    c.best_reward.push_back(sum / static_cast<double>(runs.size()));
  }
  return c;
}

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
    for (int k : {10, 20, 30})
      for (int i = 0; i < 4; ++i)
        for (int s = 1; s <= a.runs; ++s) jobs.push_back({i, "pf", k, s});
  // Anytime curves on the 10-waypoint scenario: the heuristic and the exact search, once each.
  std::vector<BenchmarkJob> anytime_jobs;
  for (const char* p : {"beam", "exact", "bt-safe"})
    if (registry.find(p)) anytime_jobs.push_back({3, p, 0, 0});
  jobs.insert(jobs.end(), anytime_jobs.begin(), anytime_jobs.end());

  const int threads = a.threads > 0 ? a.threads : std::max(1u, std::thread::hardware_concurrency());
  std::fprintf(stderr, "pdm bench paper: %zu runs on %d threads\n", jobs.size(), threads);
  std::vector<BenchmarkRun> runs = runAll(jobs, problems, registry, threads);
  for (const BenchmarkRun& r : runs)
    if (r.job.planner == "bt" || r.job.planner == "pf") bench.runs.push_back(r);

  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  std::ofstream md(a.out + "/paper_tables.md"), csv(a.out + "/paper_tables.csv");
  if (ec || !md || !csv) {
    std::cerr << "pdm bench: cannot write into " << a.out << "\n";
    return kExitBadInput;
  }
  writePaperTablesMarkdown(bench, md);
  writePaperTablesCsv(bench, csv);
  writePaperTablesMarkdown(bench, std::cout);

  // Anytime curves: PF per K averaged over its runs, the others as run.
  std::vector<AnytimeCurve> curves;
  for (int k : {10, 20, 30}) {
    const auto pf = bench.pf(3, k);
    if (!pf.empty()) curves.push_back(meanCurve("PF K=" + std::to_string(k) + " (mean of runs)", pf));
  }
  for (const BenchmarkRun& r : runs)
    if (r.job.planner != "bt" && r.job.planner != "pf") curves.push_back(meanCurve(r.job.planner, {&r}));
  std::ofstream any(a.out + "/anytime_paper-10wp.csv");
  any << "planner,legs,best_reward\n";
  for (const AnytimeCurve& c : curves)
    for (std::size_t i = 0; i < c.legs.size(); ++i) any << c.label << "," << c.legs[i] << "," << c.best_reward[i] << "\n";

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
            << (figuresAvailable() ? ", figure4_reward.png, figure5_calls.png, anytime_paper-10wp.png" : "") << "\n";
  return kExitOk;
}

}  // namespace

void addBenchCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<BenchArgs>();
  auto* bench = app.add_subcommand("bench", "Benchmarks of the planners");
  bench->require_subcommand(1);
  auto* paper = bench->add_subcommand(
      "paper",
      "The paper's benchmark: BT once and PF (K = 10, 20, 30) --runs seeded times on paper-07..10; prints and "
      "writes Tables 2-5 with the paper's figures beside ours, Figures 4-5 and anytime curves as PNG");
  paper->add_option("--runs", args->runs, "seeded PF runs per scenario and K (the paper: 30)")->capture_default_str();
  paper->add_option("--out", args->out, "directory for the tables and figures")->capture_default_str();
  paper->add_option("--threads", args->threads, "worker threads (default: all cores)");
  paper->add_option("--scenarios", args->scenarios, "directory holding paper-07wp.json .. paper-10wp.json")
      ->capture_default_str();
  paper->callback([&ctx, args] { runGuarded(ctx, "bench", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
