// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_large_command.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>

#include "bench_figures.h"
#include "bench_runner.h"
#include "mission/route_prediction.h"
#include "io/scenario_generator.h"
#include "paper_benchmark.h"
#include "scenario_argument.h"

namespace pdm::cli {
namespace {

struct LargeArgs {
  int generated = 10;        // generated scenarios besides the bundled ones
  int waypoints = 25;        // their size
  double budget_s = 1.0;     // the heuristic's wall-time budget; the best known gets 100x
  int runs = 5;              // PF runs per K for the anytime curves
  std::string out = "bench-out";
  int threads = 0;
  std::string scenarios = PDM_SOURCE_DIR "/scenarios";
};

constexpr const char* kBundled[] = {"random-15wp-s1", "random-15wp-s2", "random-15wp-s3", "random-20wp-s1",
                                    "random-25wp-s1"};
constexpr double kBestKnownFactor = 100.0;

struct ScenarioRow {
  std::string name;
  int waypoints = 0;
  const BenchmarkRun* exact = nullptr;       // 100x budget
  const BenchmarkRun* beam_long = nullptr;   // 100x budget
  const BenchmarkRun* beam = nullptr;        // the budget
  const BenchmarkRun* pf = nullptr;          // K = 10, seed 1, no budget
  [[nodiscard]] double bestKnown() const {
    return std::max({exact->reward, beam_long->reward, beam->reward, pf->reward});
  }
};

std::string percent(double part, double whole) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", whole > 0.0 ? 100.0 * part / whole : 0.0);
  return buf;
}

void writeTable(const std::vector<ScenarioRow>& rows, const LargeArgs& a, std::ostream& md, std::ostream& csv) {
  md << "| scenario | N | best known | exact (" << tableNumber(kBestKnownFactor * a.budget_s) << " s) | exact s | exact legs "
     << "| beam (" << tableNumber(a.budget_s) << " s) | beam / best | beam s | beam legs | PF K=10 | PF / best | PF calls |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  csv << "scenario,waypoints,best_known,exact_reward,exact_status,exact_wall_s,exact_legs,beam_reward,"
         "beam_fraction,beam_wall_s,beam_legs,pf_reward,pf_fraction,pf_calls\n";
  for (const ScenarioRow& r : rows) {
    const double best = r.bestKnown();
    md << "| " << r.name << " | " << r.waypoints << " | " << best << " | " << r.exact->reward << " ("
       << planStatusName(r.exact->status) << ") | " << tableNumber(r.exact->wall_s) << " | " << r.exact->counters.legs
       << " | " << r.beam->reward << " | " << percent(r.beam->reward, best) << " | " << tableNumber(r.beam->wall_s)
       << " | " << r.beam->counters.legs
       << " | " << r.pf->reward << " | " << percent(r.pf->reward, best) << " | " << r.pf->counters.calls << " |\n";
    csv << r.name << "," << r.waypoints << "," << best << "," << r.exact->reward << ","
        << planStatusName(r.exact->status) << "," << r.exact->wall_s << "," << r.exact->counters.legs << ","
        << r.beam->reward << "," << (best > 0 ? r.beam->reward / best : 0.0) << "," << r.beam->wall_s << ","
        << r.beam->counters.legs << "," << r.pf->reward << "," << (best > 0 ? r.pf->reward / best : 0.0) << ","
        << r.pf->counters.calls << "\n";
  }
}

// The figures the targets are judged by, in one paragraph under the table.
void writeSummary(const std::vector<ScenarioRow>& rows, const LargeArgs& a, std::ostream& md) {
  std::vector<double> exact15;
  int proven = 0, beam_within = 0, n25 = 0, beam25_within = 0;
  double beam_min = 1.0, beam_sum = 0.0;
  for (const ScenarioRow& r : rows) {
    const double best = r.bestKnown();
    const double f = best > 0 ? r.beam->reward / best : 1.0;
    if (r.exact->status == PlanStatus::Optimal) ++proven;
    if (r.waypoints == 15) exact15.push_back(r.exact->wall_s);
    beam_min = std::min(beam_min, f);
    beam_sum += f;
    if (f >= 0.99) ++beam_within;
    if (r.waypoints >= 25) {
      ++n25;
      if (f >= 0.99) ++beam25_within;
    }
  }
  md << "\n- exact proved the optimum on " << proven << " of " << rows.size() << " scenarios";
  if (!exact15.empty())
    md << "; on the 15-waypoint ones in at most " << tableNumber(*std::max_element(exact15.begin(), exact15.end()))
       << " s (median " << tableNumber(median(exact15)) << " s)";
  md << ".\n- beam with " << tableNumber(a.budget_s) << " s: mean " << percent(beam_sum / rows.size(), 1.0)
     << " of the best known, lowest " << percent(beam_min, 1.0) << "; within 1 % on " << beam_within << " of "
     << rows.size() << " (25 waypoints and more: " << beam25_within << " of " << n25 << ").\n";
}

// The bundled scenarios and the generated ones, as planning problems.
struct LargeProblems {
  std::vector<std::string> names;
  std::vector<int> sizes;  // waypoints
  std::vector<std::shared_ptr<const ReplanningProblem>> problems;
  std::vector<int> skipped;  // generated seeds without a route home
};

// False (after saying why) when a bundled scenario cannot be read.
bool readProblems(const LargeArgs& a, LargeProblems& p) {
  for (const char* name : kBundled) {
    const auto scenario = loadScenarioOrReport(a.scenarios + "/" + name + ".json", "bench");
    if (!scenario) return false;
    p.names.emplace_back(name);
    p.sizes.push_back(static_cast<int>(scenario->waypoints.size()));
    p.problems.push_back(buildReplanningProblem(*scenario));
  }
  // Generated seeds start at 2: seed 1 of 25 waypoints is bundled as random-25wp-s1. A scenario where not
  // even the direct return home is flyable after the fault (e.g. home's airspeed beyond the one motor's
  // thrust) has no route at all and measures nothing: it is skipped and named.
  const std::size_t wanted = std::size(kBundled) + static_cast<std::size_t>(a.generated);
  for (int s = 2; p.problems.size() < wanted && s < 102 + 20 * a.generated; ++s) {
    GeneratorOptions g;
    g.waypoints = a.waypoints;
    g.seed = static_cast<std::uint64_t>(s);
    auto problem = buildReplanningProblem(generateScenario(g));
    if (!predictRoute(*problem, {problem->home_id}).outcome.ok()) {
      p.skipped.push_back(s);
      continue;
    }
    p.names.push_back("generated-" + std::to_string(a.waypoints) + "wp-s" + std::to_string(s));
    p.sizes.push_back(a.waypoints);
    p.problems.push_back(std::move(problem));
  }
  if (!p.skipped.empty()) {
    std::cerr << "pdm bench large: skipped generated seed(s)";
    for (int s : p.skipped) std::cerr << " " << s;
    std::cerr << ": no route gets home after the fault\n";
  }
  return true;
}

// Anytime curves on the bundled 25-waypoint scenario (index 4): PF per K over seeds; beam and exact run
// with the table's jobs.
constexpr int kAnytimeScenario = 4;

// Per problem exact and beam with the long budget, beam with the budget, PF K=10 (four runs each, in that
// order), then the anytime curves' PF runs.
std::vector<BenchmarkRun> runPlanners(const LargeArgs& a, const LargeProblems& p,
                                      const PlannerRegistry& registry) {
  std::vector<BenchmarkJob> jobs;
  const double long_s = kBestKnownFactor * a.budget_s;
  for (int i = 0; i < static_cast<int>(p.problems.size()); ++i) {
    jobs.push_back({i, "exact", 0, 0, long_s});
    jobs.push_back({i, "beam", 0, 0, long_s});
    jobs.push_back({i, "beam", 0, 0, a.budget_s});
    jobs.push_back({i, "pf", 10, 1, 0.0});
  }
  for (int k : kPaperParticleCounts)
    for (int s = 1; s <= a.runs; ++s) jobs.push_back({kAnytimeScenario, "pf", k, s, 0.0});

  const int threads = benchThreads(a.threads);
  std::fprintf(stderr, "pdm bench large: %zu runs on %d threads (%zu scenarios)\n", jobs.size(), threads,
               p.problems.size());
  return runAll(jobs, p.problems, registry, threads);
}

// The anytime curves' CSV, and their figure when the GUI libraries are built. False (after saying why)
// when the figure cannot be drawn.
bool writeAnytimeCurves(const LargeArgs& a, const LargeProblems& p, const std::vector<BenchmarkRun>& runs,
                        const std::vector<ScenarioRow>& rows) {
  std::vector<AnytimeCurve> curves;
  for (int k : kPaperParticleCounts) {
    std::vector<const BenchmarkRun*> pf;
    for (std::size_t j = 4 * p.problems.size(); j < runs.size(); ++j)
      if (runs[j].job.particles == k) pf.push_back(&runs[j]);
    curves.push_back(
        meanCurve("PF K=" + std::to_string(k) + " (mean of " + std::to_string(a.runs) + ")", pf));
  }
  curves.push_back(meanCurve("beam", {rows[kAnytimeScenario].beam_long}));
  curves.push_back(meanCurve("exact", {rows[kAnytimeScenario].exact}));
  const std::string stem = a.out + "/anytime_" + p.names[kAnytimeScenario];
  std::ofstream any(stem + ".csv");
  writeAnytimeCsv(curves, any);
  std::string error;
  if (figuresAvailable() &&
      !drawAnytimeFigure(curves, "Anytime: " + p.names[kAnytimeScenario], stem + ".png", &error)) {
    std::cerr << "pdm bench: " << error << "\n";
    return false;
  }
  std::cerr << "pdm bench: wrote " << a.out << "/large_tables.{md,csv}, " << stem << ".csv"
            << (figuresAvailable() ? ", .png" : " (no figure: built without the GUI libraries)") << "\n";
  return true;
}

int run(const LargeArgs& a) {
  if (a.generated < 0 || a.generated > 1000 || a.waypoints < 3 || a.waypoints > 60 || a.budget_s <= 0.0 ||
      a.runs < 1 || a.runs > 100) {
    std::cerr << "pdm bench large: --generated in [0, 1000], --waypoints in [3, 60], --budget > 0, --runs in "
                 "[1, 100]\n";
    return kExitBadInput;
  }
  const PlannerRegistry registry = makePlannerRegistry();
  LargeProblems p;
  if (!readProblems(a, p)) return kExitBadInput;
  const std::vector<BenchmarkRun> runs = runPlanners(a, p, registry);

  std::vector<ScenarioRow> rows(p.problems.size());
  for (std::size_t i = 0; i < p.problems.size(); ++i) {
    rows[i].name = p.names[i];
    rows[i].waypoints = p.sizes[i];
    rows[i].exact = &runs[4 * i];
    rows[i].beam_long = &runs[4 * i + 1];
    rows[i].beam = &runs[4 * i + 2];
    rows[i].pf = &runs[4 * i + 3];
  }

  auto tables = openBenchTables(a.out, "large_tables");
  if (!tables) return kExitBadInput;
  auto& [md, csv] = *tables;
  std::ostringstream table;
  writeTable(rows, a, table, csv);
  writeSummary(rows, a, table);
  if (!p.skipped.empty()) {
    table << "- skipped generated seed(s)";
    for (int s : p.skipped) table << " " << s;
    table << ": no route gets home after the fault.\n";
  }
  md << table.str();
  std::cout << table.str();
  return writeAnytimeCurves(a, p, runs, rows) ? kExitOk : kExitFailed;
}

}  // namespace

void addBenchLargeCommand(CLI::App& bench, CommandContext& ctx) {
  auto args = std::make_shared<LargeArgs>();
  auto* large = bench.add_subcommand(
      "large",
      "Beyond the paper: the bundled random-15/20/25 scenarios and --generated seeded ones; exact with 100x the "
      "budget (the optimum or best known), beam with --budget seconds, PF K=10; tables and anytime curves");
  large->add_option("--generated", args->generated, "generated scenarios besides the bundled ones")
      ->capture_default_str();
  large->add_option("--waypoints", args->waypoints, "waypoints of each generated scenario")->capture_default_str();
  large->add_option("--budget", args->budget_s, "the heuristic's wall-time budget in seconds")->capture_default_str();
  large->add_option("--runs", args->runs, "PF runs per K for the anytime curves")->capture_default_str();
  large->add_option("--out", args->out, "directory for the tables and figures")->capture_default_str();
  large->add_option("--threads", args->threads, "worker threads (default: all cores)");
  large->add_option("--scenarios", args->scenarios, "directory holding the bundled random-*.json")
      ->capture_default_str();
  large->callback([&ctx, args] { runGuarded(ctx, "bench", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
