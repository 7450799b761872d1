// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_preflight_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include "bench_figures.h"
#include "bench_runner.h"
#include "number_checks.h"
#include "paper_benchmark.h"
#include "parallel/worker_pool.h"
#include "planning/flight_model_factory.h"
#include "planning/mission_upper_bound.h"
#include "scenario_argument.h"

namespace pdm::cli {
namespace {

struct PreflightArgs {
  std::string out = "bench-out";
  double long_s = 600.0;  // the best known's runs
  long long_legs = 0;     // and their budget of legs; 0: none
  std::string budgets = "1,5,30";
  int threads = 0;
  std::vector<std::string> only;
  std::string scenarios = PDM_SOURCE_DIR "/scenarios";
  double bound_s = 60.0;  // the certificate's search per scenario
  int bound_sectors = 0;  // > 0: a second certificate on the heading-sector graph, the lower of the two kept
};

constexpr const char* kPreflight[] = {"preflight-15wp-s1",  "preflight-15wp-s2", "preflight-15wp-s3",
                                      "preflight-20wp-s1",  "preflight-25wp-s1", "preflight-50wp-s1",
                                      "preflight-100wp-s1", "preflight-200wp-s1"};

struct PreflightRow {
  std::string name;
  int waypoints = 0;
  const BenchmarkRun* exact = nullptr;     // --long
  const BenchmarkRun* alns = nullptr;      // --long
  std::vector<const BenchmarkRun*> timed;  // per heuristic, the longest budget
  double best = 0.0;
  std::string best_by;
  std::vector<int> best_route;      // the route of `best`: a priced certificate LP starts with its arcs
  MissionUpperBound certificate;    // an upper bound on every route's reward (planning/mission_upper_bound.h)
  double heading_free_bound = 0.0;  // with --bound-sectors: the heading-free certificate's, for the text
  double certificate_s = 0.0;
};

// The optimality gap the certificate proves: how far the best known may be below the optimum, as a share
// of the best known.
double provenGap(const PreflightRow& r) {
  return r.best > 0.0 && std::isfinite(r.certificate.bound) ? (r.certificate.bound - r.best) / r.best
                                                            : std::numeric_limits<double>::infinity();
}

// The best reward a run had found after `seconds` (the planners are anytime: a budget of that many seconds
// would have stopped it there).
double bestAfter(const BenchmarkRun& r, double seconds) {
  double best = 0.0;
  for (const AnytimePoint& p : r.history)
    if (p.elapsed_s <= seconds) best = std::max(best, p.best_reward);
  return best;
}

AnytimeCurve timeCurve(const std::string& label, const BenchmarkRun& r, double until_s) {
  AnytimeCurve c;
  c.label = label;
  for (const AnytimePoint& p : r.history) {
    if (p.elapsed_s > until_s) break;
    c.legs.push_back(p.elapsed_s);  // x: seconds
    c.best_reward.push_back(p.best_reward);
  }
  c.legs.push_back(std::min(until_s, r.wall_s));
  c.best_reward.push_back(bestAfter(r, until_s));
  return c;
}

void writeTables(const std::vector<PreflightRow>& rows, const std::vector<std::string>& heuristics,
                 const std::vector<double>& budgets, const PreflightArgs& a, std::ostream& md,
                 std::ostream& csv) {
  md << "| scenario | N | best known | found by | upper bound | gap | exact (" << tableNumber(a.long_s)
     << " s) | exact s | exact legs |";
  std::string rule = "|---|---|---|---|---|---|---|---|---|";
  for (const std::string& h : heuristics)
    for (double b : budgets) {
      md << " " << h << " " << tableNumber(b) << " s |";
      rule += "---|";
    }
  md << "\n" << rule << "\n";
  csv << "scenario,waypoints,best_known,planner,budget_s,reward,fraction,status,wall_s,calls,legs,"
         "upper_bound,gap\n";
  for (const PreflightRow& r : rows) {
    md << "| " << r.name << " | " << r.waypoints << " | " << r.best << " | " << r.best_by << " | "
       << r.certificate.bound << (r.certificate.complete ? "" : " (stopped)") << " | "
       << tableNumber(100.0 * provenGap(r), "%.1f") << " % | " << r.exact->reward << " "
       << planStatusName(r.exact->status) << " | " << tableNumber(r.exact->wall_s) << " | "
       << r.exact->counters.legs << " |";
    auto row = [&](const BenchmarkRun& run, const std::string& planner, double budget, double reward) {
      csv << r.name << "," << r.waypoints << "," << r.best << "," << planner << "," << budget << "," << reward
          << "," << (r.best > 0 ? reward / r.best : 0.0) << "," << planStatusName(run.status) << ","
          << run.wall_s << "," << run.counters.calls << "," << run.counters.legs << "," << r.certificate.bound
          << "," << provenGap(r) << "\n";
    };
    row(*r.exact, "exact", a.long_s, r.exact->reward);
    row(*r.alns, "alns", a.long_s, r.alns->reward);
    for (std::size_t h = 0; h < heuristics.size(); ++h)
      for (double b : budgets) {
        const double reward = bestAfter(*r.timed[h], b);
        md << " " << tableNumber(r.best > 0 ? 100.0 * reward / r.best : 0.0, "%.1f") << " % |";
        row(*r.timed[h], heuristics[h], b, reward);
      }
    md << "\n";
  }
}

// The figures the targets are judged by, under the table.
void writeSummary(const std::vector<PreflightRow>& rows, const std::vector<double>& budgets, std::ostream& md,
                  const std::vector<std::string>& heuristics) {
  std::vector<double> proof15;
  int proven = 0;
  for (const PreflightRow& r : rows) {
    if (r.exact->status != PlanStatus::Optimal) continue;
    ++proven;
    if (r.waypoints == 15) proof15.push_back(r.exact->wall_s);
  }
  md << "\n- exact proved the optimum on " << proven << " of " << rows.size() << " scenarios";
  if (!proof15.empty())
    md << "; the 15-waypoint ones in at most "
       << tableNumber(*std::max_element(proof15.begin(), proof15.end())) << " s (median "
       << tableNumber(median(proof15)) << " s)";
  for (const PreflightRow& r : rows)
    if (r.waypoints == 20 && r.exact->status == PlanStatus::Optimal)
      md << "; " << r.name << " in " << tableNumber(r.exact->wall_s) << " s";
  md << ".\n";
  md << "- the proven optimality gap (upper bound - best known) / best known:";
  for (const PreflightRow& r : rows)
    md << " " << r.name << " " << tableNumber(100.0 * provenGap(r), "%.1f") << " % ("
       << (r.certificate.complete ? "search complete" : "search stopped") << ", " << r.certificate.nodes
       << " nodes, " << tableNumber(r.certificate_s) << " s"
       << (r.certificate.sectors > 0
               ? ", " + std::to_string(r.certificate.sectors) + " heading sectors; heading-free " +
                     tableNumber(r.heading_free_bound)
               : std::string())
       << ")" << (&r == &rows.back() ? "" : ",");
  md << ".\n";
  const auto alns = std::find(heuristics.begin(), heuristics.end(), "alns");
  if (alns == heuristics.end()) return;
  const std::size_t h = static_cast<std::size_t>(alns - heuristics.begin());
  for (double b : budgets) {
    md << "- alns with " << tableNumber(b) << " s:";
    for (const PreflightRow& r : rows)
      md << " " << r.name << " "
         << tableNumber(r.best > 0 ? 100.0 * bestAfter(*r.timed[h], b) / r.best : 0.0, "%.1f") << " %"
         << (&r == &rows.back() ? "" : ",");
    md << " of the best known.\n";
  }
}

// --budgets as sorted seconds; nullopt (after saying why) when one is not a positive number or --long is not.
std::optional<std::vector<double>> readBudgets(const PreflightArgs& a) {
  std::vector<double> budgets;
  std::stringstream ss(a.budgets);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      budgets.push_back(std::stod(item));
    } catch (const std::exception&) {
      budgets.push_back(-1.0);
    }
  }
  std::sort(budgets.begin(), budgets.end());
  if (budgets.empty() || budgets.front() <= 0.0 || !(a.long_s > 0.0)) {
    std::cerr << "pdm bench preflight: --budgets must be positive seconds (e.g. 1,5,30) and --long > 0\n";
    return std::nullopt;
  }
  return budgets;
}

// The preflight scenarios --scenario picks (all without it), read and made planning problems.
struct PreflightProblems {
  std::vector<std::string> names;
  std::vector<std::shared_ptr<const ReplanningProblem>> problems;
  std::vector<int> sizes;  // waypoints
};

// False (after saying why) when a scenario cannot be read or --scenario names none of them.
bool readProblems(const PreflightArgs& a, PreflightProblems& p) {
  for (const char* name : kPreflight) {
    if (!a.only.empty() && std::find(a.only.begin(), a.only.end(), name) == a.only.end()) continue;
    const auto scenario = loadScenarioOrReport(a.scenarios + "/" + name + ".json", "bench");
    if (!scenario) return false;
    p.names.emplace_back(name);
    p.sizes.push_back(static_cast<int>(scenario->waypoints.size()));
    p.problems.push_back(buildReplanningProblem(*scenario));
  }
  if (p.problems.empty()) {
    std::cerr << "pdm bench preflight: --scenario names none of the preflight scenarios\n";
    return false;
  }
  return true;
}

struct PreflightRuns {
  std::vector<BenchmarkRun> long_runs;   // per problem: exact, alns
  std::vector<BenchmarkRun> timed_runs;  // per problem, per heuristic: the longest budget
};

// The long runs, side by side on the threads (each single-threaded), then the timed heuristics one at a
// time with the whole machine.
PreflightRuns runPlanners(const PreflightArgs& a, const PreflightProblems& p, const PlannerRegistry& registry,
                          const std::vector<std::string>& heuristics, double longest_budget_s) {
  PreflightRuns runs;
  std::vector<BenchmarkJob> long_jobs;
  for (int i = 0; i < static_cast<int>(p.problems.size()); ++i) {
    long_jobs.push_back({i, "exact", 0, 0, a.long_s, {{"threads", "1"}}, a.long_legs});
    // Its whole budget, not until it stalls: the best known should be as good as it gets.
    long_jobs.push_back(
        {i, "alns", 0, 0, a.long_s, {{"threads", "1"}, {"patience", "100000000"}}, a.long_legs});
  }
  const int threads = benchThreads(a.threads);
  std::fprintf(stderr, "pdm bench preflight: %zu long runs of %g s on %d threads\n", long_jobs.size(),
               a.long_s, threads);
  runs.long_runs = runAll(long_jobs, p.problems, registry, threads);
  std::vector<BenchmarkJob> timed_jobs;
  for (int i = 0; i < static_cast<int>(p.problems.size()); ++i)
    for (const std::string& h : heuristics) timed_jobs.push_back({i, h, 10, 1, longest_budget_s, {}});
  std::fprintf(stderr, "pdm bench preflight: %zu timed runs of %g s, one at a time\n", timed_jobs.size(),
               longest_budget_s);
  runs.timed_runs = runAll(timed_jobs, p.problems, registry, 1);
  return runs;
}

// One row per scenario: its runs, and the best reward any of them found (and which).
std::vector<PreflightRow> scenarioRows(const PreflightArgs& a, const PreflightProblems& p,
                                       const PreflightRuns& runs, const std::vector<std::string>& heuristics,
                                       double longest_budget_s) {
  std::vector<PreflightRow> rows(p.problems.size());
  for (std::size_t i = 0; i < p.problems.size(); ++i) {
    PreflightRow& r = rows[i];
    r.name = p.names[i];
    r.waypoints = p.sizes[i];
    r.exact = &runs.long_runs[2 * i];
    r.alns = &runs.long_runs[2 * i + 1];
    for (std::size_t h = 0; h < heuristics.size(); ++h)
      r.timed.push_back(&runs.timed_runs[i * heuristics.size() + h]);
    auto consider = [&](const BenchmarkRun& run, const std::string& by) {
      if (run.reward > r.best) {
        r.best = run.reward;
        r.best_by = by;
        r.best_route = run.route;
      }
    };
    consider(*r.exact, std::string("exact (") + std::string(planStatusName(r.exact->status)) + ")");
    consider(*r.alns, "alns " + tableNumber(a.long_s) + " s");
    for (std::size_t h = 0; h < heuristics.size(); ++h)
      consider(*r.timed[h], heuristics[h] + " " + tableNumber(longest_budget_s) + " s");
  }
  return rows;
}

// Per scenario, the certificate: the LP bound on the rung's admissible leg costs, its branch and bound
// given the best known as the floor and --bound seconds; the scenarios side by side on the --threads (each
// certificate builds its own LP and runs on one thread).
void certify(const PreflightArgs& a, const PreflightProblems& p, std::vector<PreflightRow>& rows) {
  const int threads = benchThreads(a.threads);
  std::fprintf(stderr,
               "pdm bench preflight: the upper bounds of %zu scenarios, at most %g s each, on %d threads\n",
               rows.size(), a.bound_s, threads);
  WorkerPool pool(threads);
  pool.parallelFor(rows.size(), [&](std::size_t i) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto elapsed = [t0] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    MissionBoundOptions o;
    o.floor = rows[i].best;
    o.known_route = rows[i].best_route;
    o.node_limit = std::numeric_limits<long>::max();
    o.stop_requested = [&] { return elapsed() > a.bound_s; };
    rows[i].certificate = missionUpperBound(*p.problems[i], *makeFlightModel(p.problems[i]), o);
    rows[i].heading_free_bound = rows[i].certificate.bound;
    if (a.bound_sectors > 0 && rows[i].certificate.bound > rows[i].best) {
      // Both are upper bounds, so the lower holds; the sector graph gets --bound seconds of its own.
      o.heading_sectors = a.bound_sectors;
      const double used = elapsed();
      o.stop_requested = [&] { return elapsed() - used > a.bound_s; };
      const MissionUpperBound by_sector =
          missionUpperBound(*p.problems[i], *makeFlightModel(p.problems[i]), o);
      if (by_sector.bound < rows[i].certificate.bound) rows[i].certificate = by_sector;
    }
    rows[i].certificate_s = elapsed();
  });
}

// Per scenario, the anytime curves (CSV, and a figure when the GUI libraries are built). False (after
// saying why) when a figure cannot be drawn.
bool writeAnytimeCurves(const std::vector<PreflightRow>& rows, const std::vector<std::string>& heuristics,
                        double longest_budget_s, const PreflightArgs& a) {
  std::string error;
  for (const PreflightRow& r : rows) {
    std::vector<AnytimeCurve> curves;
    for (std::size_t h = 0; h < heuristics.size(); ++h)
      curves.push_back(timeCurve(heuristics[h], *r.timed[h], longest_budget_s));
    curves.push_back(timeCurve("exact", *r.exact, longest_budget_s));
    const std::string stem = a.out + "/anytime_" + r.name;
    std::ofstream any(stem + ".csv");
    any << "planner,seconds,best_reward\n";
    for (const AnytimeCurve& c : curves)
      for (std::size_t k = 0; k < c.legs.size(); ++k)
        any << c.label << "," << c.legs[k] << "," << c.best_reward[k] << "\n";
    if (figuresAvailable() &&
        !drawAnytimeFigure(curves, "Before take-off: " + r.name, stem + ".png", &error, "seconds")) {
      std::cerr << "pdm bench: " << error << "\n";
      return false;
    }
  }
  return true;
}

int run(const PreflightArgs& a) {
  const auto budgets = readBudgets(a);
  if (!budgets) return kExitBadInput;
  const PlannerRegistry registry = makePlannerRegistry();
  std::vector<std::string> heuristics;
  for (const PlannerInfo& p : registry.planners())
    if (!p.exact) heuristics.push_back(p.name);
  PreflightProblems problems;
  if (!readProblems(a, problems)) return kExitBadInput;
  auto tables = openBenchTables(a.out, "preflight_tables");
  if (!tables) return kExitBadInput;

  const PreflightRuns runs = runPlanners(a, problems, registry, heuristics, budgets->back());
  std::vector<PreflightRow> rows = scenarioRows(a, problems, runs, heuristics, budgets->back());
  certify(a, problems, rows);

  auto& [md, csv] = *tables;
  std::ostringstream table;
  writeTables(rows, heuristics, *budgets, a, table, csv);
  writeSummary(rows, *budgets, table, heuristics);
  md << table.str();
  std::cout << table.str();
  if (!writeAnytimeCurves(rows, heuristics, budgets->back(), a)) return kExitFailed;
  std::cerr << "pdm bench: wrote " << a.out << "/preflight_tables.{md,csv} and anytime_preflight-*.csv"
            << (figuresAvailable() ? ", .png" : " (no figures: built without the GUI libraries)") << "\n";
  return kExitOk;
}

}  // namespace

void addBenchPreflightCommand(CLI::App& bench, CommandContext& ctx) {
  auto args = std::make_shared<PreflightArgs>();
  auto* sub = bench.add_subcommand("preflight",
                                   "Planning before take-off on the bundled preflight scenarios: the best "
                                   "known (exact and alns for --long "
                                   "seconds, every heuristic's longest budget), exact's status, time and "
                                   "legs, each heuristic at --budgets "
                                   "seconds as a fraction of it; tables and anytime curves");
  sub->add_option("--out", args->out, "directory for the tables and figures")->capture_default_str();
  sub->add_option("--long", args->long_s, "seconds of the best known's runs (exact, alns)")
      ->capture_default_str();
  sub->add_option("--long-legs", args->long_legs,
                  "and a budget of legs integrated for them, whichever ends first (reproducible on any "
                  "machine; default: none)")
      ->check(nonNegativeNumber());
  sub->add_option("--budgets", args->budgets, "the heuristics' budgets in seconds, comma-separated")
      ->capture_default_str();
  sub->add_option("--threads", args->threads, "threads for the long runs (default: all cores)");
  sub->add_option("--bound", args->bound_s,
                  "seconds of the upper bound's branch and bound per scenario (docs/planning.md section 17)")
      ->capture_default_str()
      ->check(positiveNumber());
  sub->add_option("--bound-sectors", args->bound_sectors,
                  "also bound on the graph of Q heading sectors per waypoint, --bound seconds more, and keep "
                  "the lower bound (docs/planning.md section 17; 0: heading-free only)")
      ->capture_default_str()
      ->check(CLI::Range(0, 360));
  sub->add_option("--scenario", args->only,
                  "only this preflight scenario (repeatable), e.g. preflight-15wp-s2");
  sub->add_option("--scenarios", args->scenarios, "directory holding the bundled preflight-*.json")
      ->capture_default_str();
  sub->callback([&ctx, args] { runGuarded(ctx, "bench", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
