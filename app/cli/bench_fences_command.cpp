// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_fences_command.h"

#include <chrono>
#include <cmath>
#include <iostream>

#include "bench_runner.h"
#include "io/number_text.h"
#include "mission/leg_table.h"
#include "mission/replanning_problem.h"
#include "mission/route_prediction.h"
#include "number_checks.h"
#include "planning/planner_registry.h"
#include "scenario_argument.h"

namespace pdm::cli {
namespace {

struct FencesArgs {
  int runs = 5;
  std::string out = "bench-out";
  std::string scenarios = PDM_SOURCE_DIR "/scenarios";
  std::vector<std::string> planners{"exact", "bt-safe", "beam"};
};

struct FenceRow {
  std::string scenario, planner, status, route;
  std::vector<int> route_ids;
  double reward = 0.0, energy_wh = 0.0, wall_s = 0.0;
  long calls = 0, legs = 0;
  bool solved = false;
};

FenceRow planRow(const std::string& label, const Scenario& s, const std::string& planner, int runs) {
  FenceRow row;
  row.scenario = label;
  row.planner = planner;
  const PlannerRegistry registry = makePlannerRegistry();
  std::vector<double> walls;
  PlanResult r;
  for (int k = 0; k < runs; ++k) {
    // The problem is built afresh each time: the planning time covers the same work every run.
    const auto t0 = std::chrono::steady_clock::now();
    const auto problem = buildReplanningProblem(s);
    r = registry.create(planner, registry.paramsFor(planner))->solve(problem, {}, nullptr);
    walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (k + 1 < runs) continue;
    row.status = std::string(planStatusName(r.status));
    row.solved = r.has_solution;
    row.calls = r.counters.calls;
    row.legs = r.counters.legs;
    if (r.has_solution) {
      row.reward = r.best_reward;
      row.route = idListText(r.best_route, " ");
      row.route_ids = r.best_route;
      const RoutePrediction p = predictRoute(*problem, r.best_route);
      row.energy_wh = energyUsedWh(*problem->model, problem->start, p.outcome.end);
    }
  }
  row.wall_s = median(walls);
  return row;
}

// A no-fly circle over the middle of the longest leg after the fault of `route`, as large as keeps 100 m
// (beyond a 50 m margin) from every waypoint, home and the fault point, at most 400 m.
Scenario withZoneOverLongestLeg(const Scenario& s, const ReplanningProblem& p,
                                const std::vector<int>& route) {
  double best = -1.0, cx = 0.0, cy = 0.0;
  double fx = p.start.x_m, fy = p.start.y_m;
  for (int id : route) {
    const Waypoint& w = p.waypoint(id);
    const double len = std::hypot(w.x_m - fx, w.y_m - fy);
    if (len > best) best = len, cx = 0.5 * (w.x_m + fx), cy = 0.5 * (w.y_m + fy);
    fx = w.x_m, fy = w.y_m;
  }
  double r = 400.0;
  for (const Waypoint& w : s.waypoints) r = std::min(r, std::hypot(w.x_m - cx, w.y_m - cy) - 150.0);
  r = std::min(r, std::hypot(p.start.x_m - cx, p.start.y_m - cy) - 150.0);
  Scenario out = s;
  out.name += ", no-fly circle over the optimum's longest leg";
  Geofence f;
  f.margin_m = 50.0;
  f.circles.push_back({false, cx, cy, std::max(r, 100.0)});
  out.geofence = f;
  return out;
}

Scenario severeFault(const Scenario& paper, bool with_field) {
  Scenario s = paper;
  s.faults[0].efficiency = 0.05;
  s.name = with_field ? "severe fault, field 600 m away" : "severe fault";
  if (!with_field) return s;
  const auto p = buildReplanningProblem(s);
  const double d = std::hypot(p->start.x_m, p->start.y_m);
  s.rally_points.push_back({101, "Field B", p->start.x_m * (1 - 600 / d), p->start.y_m * (1 - 600 / d), 0.0});
  return s;
}

int run(const FencesArgs& a) {
  auto files = openBenchTables(a.out, "fence_tables");
  if (!files) return kExitBadInput;
  const auto paper = loadScenarioOrReport(a.scenarios + "/paper-10wp.json", "bench");
  const auto fenced = loadScenarioOrReport(a.scenarios + "/paper-10wp-fenced.json", "bench");
  if (!paper || !fenced) return kExitBadInput;
  // One zone for every planner: over the longest leg of the proven optimum (exact's).
  const FenceRow optimum = planRow("paper-10wp", *paper, "exact", 1);
  const Scenario zoned = withZoneOverLongestLeg(*paper, *buildReplanningProblem(*paper), optimum.route_ids);
  std::vector<FenceRow> rows;
  for (const std::string& planner : a.planners) {
    std::cerr << "pdm bench fences: " << planner << "\n";
    rows.push_back(planRow("paper-10wp", *paper, planner, a.runs));
    rows.push_back(planRow("paper-10wp + zone over the optimum's longest leg", zoned, planner, a.runs));
    rows.push_back(planRow("paper-10wp-fenced", *fenced, planner, a.runs));
    rows.push_back(planRow("paper-10wp, motor 2 at 0.05", severeFault(*paper, false), planner, a.runs));
    rows.push_back(
        planRow("paper-10wp, motor 2 at 0.05, field 600 m away", severeFault(*paper, true), planner, a.runs));
  }
  files->csv << "scenario,planner,status,reward,route,energy_wh,calls,legs,wall_s,wall_ratio\n";
  files->md << "| scenario | planner | status | reward | route | energy (Wh) | calls | legs | wall (s) | x "
               "paper-10 |\n"
               "|---|---|---|---|---|---|---|---|---|---|\n";
  double base_wall = 0.0;  // the same planner's on paper-10 without a fence
  for (const FenceRow& r : rows) {
    if (r.scenario == "paper-10wp") base_wall = r.wall_s;
    const double ratio = base_wall > 0.0 ? r.wall_s / base_wall : 0.0;
    files->csv << '"' << r.scenario << "\"," << r.planner << ',' << r.status << ','
               << shortestNumber(r.reward) << ",\"" << r.route << "\"," << shortestNumber(r.energy_wh) << ','
               << r.calls << ',' << r.legs << ',' << shortestNumber(r.wall_s) << ',' << shortestNumber(ratio)
               << "\n";
    files->md << "| " << r.scenario << " | " << r.planner << " | " << r.status << " | "
              << (r.solved ? tableNumber(r.reward, "%.0f") : "-") << " | " << (r.solved ? r.route : "-")
              << " | " << (r.solved ? tableNumber(r.energy_wh, "%.1f") : "-") << " | " << r.calls << " | "
              << r.legs << " | " << tableNumber(r.wall_s, "%.3f") << " | " << tableNumber(ratio, "%.2f")
              << " |\n";
  }
  std::cout << "pdm bench fences: wrote " << a.out << "/fence_tables.{md,csv}\n";
  return kExitOk;
}

}  // namespace

void addBenchFencesCommand(CLI::App& bench, CommandContext& ctx) {
  auto args = std::make_shared<FencesArgs>();
  auto* sub = bench.add_subcommand(
      "fences",
      "What geofences and rally points cost and buy on paper-10: the plan without a fence, with a no-fly "
      "circle "
      "over its optimum's longest leg, the bundled paper-10wp-fenced, and the severe fault without and with "
      "a "
      "field 600 m from the fault point; reward, route, energy, calls, legs and the median planning time "
      "(fence_tables.md, .csv; docs/benchmarks.md)");
  sub->add_option("--runs", args->runs, "planning runs per row (the median time is reported)")
      ->capture_default_str()
      ->check(positiveNumber());
  sub->add_option("--out", args->out, "directory for the tables")->capture_default_str();
  sub->add_option("--scenarios", args->scenarios,
                  "directory holding paper-10wp.json and paper-10wp-fenced.json")
      ->capture_default_str();
  sub->add_option("--planner", args->planners, "planners to run (repeat; default exact, bt-safe, beam)");
  sub->callback([&ctx, args] { runGuarded(ctx, "bench", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
