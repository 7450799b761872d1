// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The benchmark protocol of the paper (Section 8, docs/planning.md section 6): BT once per scenario, PF 30 seeded
// runs for K = 10, 20, 30, on paper-07 .. paper-10; Tables 2-5 in the paper's form with the paper's figures
// beside ours, plus legs integrated and wall time. One run is a plain function (runBenchmark), so callers
// may run many in parallel; the tables are computed from the collected runs. Plain data, no threads.
#include <array>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "mission/replanning_problem.h"
#include "planning/plan_result.h"
#include "planning/planner_registry.h"

namespace pdm {

// The particle counts of the paper's Tables 3, 4 and 5.
inline constexpr std::array<int, 3> kPaperParticleCounts{10, 20, 30};

struct BenchmarkJob {
  int scenario = 0;           // index into the scenario list
  std::string planner;        // "bt", "pf", ...
  int particles = 0;          // PF only
  long seed = 0;              // PF only
  double time_limit_s = 0.0;  // wall-time budget from the start of the run; 0: none
  std::vector<std::pair<std::string, std::string>> params = {};  // more planner parameters, NAME=VALUE
  long max_legs = 0;  // budget of legs integrated (deterministic, unlike the wall time); 0: none
};

struct BenchmarkRun {
  BenchmarkJob job;
  PlanStatus status = PlanStatus::Infeasible;
  bool has_solution = false;
  double reward = 0.0;
  EvaluationCounters counters;
  double wall_s = 0.0;
  std::vector<int> route;
  std::vector<AnytimePoint> history;
};

// Runs one job on its problem (thread-safe: problems are shared read-only).
[[nodiscard]] BenchmarkRun runBenchmark(const BenchmarkJob& job, std::shared_ptr<const ReplanningProblem> problem,
                                        const PlannerRegistry& registry);

struct MeanStd {
  double mean = 0.0;
  double std = 0.0;   // sample standard deviation
};
[[nodiscard]] MeanStd meanStd(const std::vector<double>& values);

// The paper's Tables 2-5 (index 0..3 = 7..10 waypoints).
struct PaperReference {
  static constexpr double bt_reward[4] = {236, 298, 383, 413};
  static constexpr double bt_calls[4] = {57, 241, 1598, 10117};
  // [K index: 10, 20, 30][scenario]
  static constexpr double pf_reward_mean[3][4] = {{230.2, 285.5, 368.6, 382.9}, {232.4, 291.3, 372.3, 393.2},
                                                  {234.0, 293.8, 375.2, 399.3}};
  static constexpr double pf_reward_std[3][4] = {{12.8, 17.4, 21.7, 39.9}, {2.5, 8.3, 14.6, 21.5},
                                                 {1.1, 5.7, 10.2, 15.6}};
  static constexpr double pf_calls_mean[3][4] = {{145.6, 199.2, 292.0, 331.2}, {288.4, 391.2, 585.9, 670.2},
                                                 {440.7, 603.8, 855.4, 1012.6}};
  static constexpr double pf_calls_std[3][4] = {{8.4, 13.8, 18.7, 20.5}, {10.2, 15.8, 20.2, 29.6},
                                                {11.5, 21.6, 35.8, 60.1}};
};

struct PaperBenchmark {
  std::vector<std::string> scenario_names;
  std::vector<int> waypoint_counts;
  std::vector<BenchmarkRun> runs;

  [[nodiscard]] const BenchmarkRun* bt(int scenario) const;
  [[nodiscard]] std::vector<const BenchmarkRun*> pf(int scenario, int particles) const;
};

// Tables 2-5 as markdown, ours beside the paper's.
void writePaperTablesMarkdown(const PaperBenchmark& b, std::ostream& out);
// One row per (table, scenario) with every figure, for scripts.
void writePaperTablesCsv(const PaperBenchmark& b, std::ostream& out);

}  // namespace pdm
