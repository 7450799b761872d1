// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_risk_command.h"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "bench_figures.h"
#include "bench_runner.h"
#include "io/number_text.h"
#include "planning/planner_registry.h"
#include "scenario_argument.h"
#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty/monte_carlo_predictor.h"

namespace pdm::cli {
namespace {

constexpr double kRisks[] = {0.01, 0.05, 0.1};

struct RiskBenchArgs {
  std::string out = "bench-out";
  int threads = 0;
  int samples = 100;
  int eval_samples = 1000;
  double time_limit_s = 60.0;
  std::string scenarios = PDM_SOURCE_DIR "/scenarios";
};

// One planned route and its out-of-sample evaluation.
struct RiskRow {
  std::string planner;
  PlanStatus status = PlanStatus::Infeasible;
  bool has_route = false;
  std::vector<int> route;
  double reward = 0.0;
  int in_sample_failures = 0;
  double wall_s = 0.0;
  PredictionSummary eval;
};

struct ScenarioRows {
  std::string name;
  int waypoints = 0;
  RiskRow deterministic;
  std::vector<RiskRow> risk;  // one per kRisks
};

PlanResult solve(const PlannerRegistry& registry, const std::string& name,
                 const std::shared_ptr<const ReplanningProblem>& p, double time_limit_s) {
  return registry.create(name, registry.paramsFor(name))
      ->solve(p, StopCondition::after(std::chrono::duration<double>(time_limit_s)), nullptr);
}

// exact under the time limit; when it stops unproven, beam on the same problem, and the better of the two.
RiskRow planRow(const PlannerRegistry& registry, const std::shared_ptr<const ReplanningProblem>& p,
                double time_limit_s) {
  PlanResult r = solve(registry, "exact", p, time_limit_s);
  std::string planner = "exact";
  if (r.status == PlanStatus::Stopped) {
    const PlanResult b = solve(registry, "beam", p, time_limit_s);
    if (b.has_solution && (!r.has_solution || b.best_reward > r.best_reward)) {
      r = b;
      planner = "beam";
    }
  }
  RiskRow row;
  row.planner = planner;
  row.status = r.status;
  row.has_route = r.has_solution;
  row.route = r.best_route;
  row.reward = r.has_solution ? r.best_reward : 0.0;
  row.in_sample_failures = r.best.failures;
  row.wall_s = r.wall_s;
  return row;
}

void evaluate(RiskRow& row, const std::shared_ptr<const ReplanningProblem>& nominal, const UncertaintySettings& u,
              std::uint64_t seed, int samples, int threads) {
  if (!row.has_route) return;
  MonteCarloOptions o;
  o.samples = samples;
  o.seed = seed;
  o.stream = SampleStream::Evaluation;
  o.threads = threads;
  row.eval = predictMonteCarlo(nominal, u, row.route, o).summary;
}

std::string pf(const RiskRow& r) {
  return r.has_route ? fixedNumber(*r.eval.p_failure, 3) + " (<= " + fixedNumber(*r.eval.p_failure_upper, 3) + ")"
                     : "-";
}

void writeMarkdown(const std::vector<ScenarioRows>& rows, const RiskBenchArgs& a, std::ostream& md) {
  md << "### Risk: the deterministic optimum against risk-aware optima (out of sample)\n\n"
     << "K = " << a.samples << " planning samples; out of sample on " << a.eval_samples
     << " evaluation samples, P(failure) (one-sided 95 % Clopper-Pearson upper bound).\n\n"
     << "| scenario | N | deterministic route | R | P(fail) | ";
  for (double r : kRisks) md << "risk " << shortestNumber(r) << ": route | R | in-sample fails | P(fail) | ";
  md << "\n|---|---|---|---|---|";
  for (std::size_t i = 0; i < std::size(kRisks); ++i) md << "---|---|---|---|";
  md << "\n";
  for (const ScenarioRows& s : rows) {
    md << "| " << s.name << " | " << s.waypoints << " | " << idListText(s.deterministic.route) << " | "
       << shortestNumber(s.deterministic.reward) << " | " << pf(s.deterministic) << " | ";
    for (const RiskRow& r : s.risk)
      md << (r.has_route ? idListText(r.route) : "none") << " | " << shortestNumber(r.reward) << " | "
         << r.in_sample_failures << "/" << a.samples << " | " << pf(r) << " | ";
    md << "\n";
  }
  md << "\nPlanner per cell: exact (time limit " << shortestNumber(a.time_limit_s)
     << " s); where it stopped unproven, the better of exact and beam:\n\n";
  for (const ScenarioRows& s : rows) {
    md << "- " << s.name << ": deterministic " << s.deterministic.planner << " ("
       << planStatusName(s.deterministic.status) << ", " << fixedNumber(s.deterministic.wall_s, 2) << " s)";
    for (std::size_t i = 0; i < s.risk.size(); ++i)
      md << "; risk " << shortestNumber(kRisks[i]) << " " << s.risk[i].planner << " ("
         << planStatusName(s.risk[i].status) << ", " << fixedNumber(s.risk[i].wall_s, 2) << " s)";
    md << "\n";
  }
}

void writeCsv(const std::vector<ScenarioRows>& rows, const RiskBenchArgs& a, std::ostream& csv) {
  csv << "scenario,waypoints,risk,planner,status,route,reward,in_sample_failures,samples,eval_samples,eval_failures,"
         "eval_p_failure,eval_p_failure_upper,wall_s\n";
  auto line = [&](const ScenarioRows& s, const std::string& risk, const RiskRow& r) {
    csv << s.name << ',' << s.waypoints << ',' << risk << ',' << r.planner << ',' << planStatusName(r.status) << ','
        << idListText(r.route, " ") << ',' << shortestNumber(r.reward) << ',' << r.in_sample_failures << ','
        << a.samples << ',' << (r.has_route ? r.eval.samples : 0) << ','
        << (r.has_route ? std::to_string(*r.eval.failures) : "") << ','
        << (r.has_route ? shortestNumber(*r.eval.p_failure) : "") << ','
        << (r.has_route ? shortestNumber(*r.eval.p_failure_upper) : "") << ',' << shortestNumber(r.wall_s) << '\n';
  };
  for (const ScenarioRows& s : rows) {
    line(s, "deterministic", s.deterministic);
    for (std::size_t i = 0; i < s.risk.size(); ++i) line(s, shortestNumber(kRisks[i]), s.risk[i]);
  }
}

int run(const RiskBenchArgs& a) {
  if (a.samples < 10 || a.samples > 10000 || a.eval_samples < 10 || a.eval_samples > 1000000 ||
      !(a.time_limit_s > 0.0)) {
    std::cerr << "pdm bench risk: --samples in [10, 10000], --eval-samples in [10, 1000000], --time-limit > 0\n";
    return kExitBadInput;
  }
  const auto preset = loadScenarioOrReport(a.scenarios + "/paper-10wp-uncertain.json", "bench risk");
  if (!preset) return kExitBadInput;
  auto tables = openBenchTables(a.out, "risk_tables");
  if (!tables) return kExitBadInput;
  const UncertaintySettings u = *preset->uncertainty;
  const int threads = benchThreads(a.threads);
  const PlannerRegistry registry = makePlannerRegistry();
  std::vector<ScenarioRows> rows;
  for (const char* name : {"paper-07wp", "paper-08wp", "paper-09wp", "paper-10wp", "random-15wp-s1",
                           "random-20wp-s1", "random-25wp-s1"}) {
    auto scenario = loadScenarioOrReport(a.scenarios + "/" + name + ".json", "bench risk");
    if (!scenario) return kExitBadInput;
    scenario->environment = preset->environment;
    scenario->uncertainty = u;
    const auto nominal = buildReplanningProblem(*scenario);
    ScenarioRows s;
    s.name = name;
    s.waypoints = static_cast<int>(scenario->waypoints.size());
    std::fprintf(stderr, "pdm bench risk: %s\n", name);
    s.deterministic = planRow(registry, nominal, a.time_limit_s);
    evaluate(s.deterministic, nominal, u, scenario->simulation.seed, a.eval_samples, threads);
    for (double risk : kRisks) {
      ChanceOptions c;
      c.samples = a.samples;
      c.risk = risk;
      c.seed = scenario->simulation.seed;
      c.threads = threads;
      RiskRow r = planRow(registry, chanceConstrainedProblem(nominal, u, c), a.time_limit_s);
      evaluate(r, nominal, u, scenario->simulation.seed, a.eval_samples, threads);
      s.risk.push_back(std::move(r));
    }
    rows.push_back(std::move(s));
  }
  auto& [md, csv] = *tables;
  writeMarkdown(rows, a, md);
  writeCsv(rows, a, csv);
  writeMarkdown(rows, a, std::cout);

  std::vector<FrontierCurve> curves;
  for (const ScenarioRows& s : rows) {
    FrontierCurve c;
    c.label = s.name;
    for (std::size_t i = 0; i < s.risk.size(); ++i) {
      if (!s.risk[i].has_route) continue;
      c.risk.push_back(kRisks[i]);
      c.p_failure.push_back(*s.risk[i].eval.p_failure);
      c.reward.push_back(s.risk[i].reward);
    }
    if (s.deterministic.has_route) {
      c.deterministic_p_failure = *s.deterministic.eval.p_failure;
      c.deterministic_reward = s.deterministic.reward;
    }
    curves.push_back(std::move(c));
  }
  std::string error;
  if (figuresAvailable() && !drawFrontierFigure(curves, a.out + "/risk_frontier.png", &error)) {
    std::cerr << "pdm bench risk: " << error << "\n";
    return kExitFailed;
  }
  std::cerr << "pdm bench risk: wrote " << a.out << "/risk_tables.{md,csv}"
            << (figuresAvailable() ? ", risk_frontier.png" : "") << "\n";
  return kExitOk;
}

}  // namespace

void addBenchRiskCommand(CLI::App& bench, CommandContext& ctx) {
  auto args = std::make_shared<RiskBenchArgs>();
  auto* sub = bench.add_subcommand(
      "risk",
      "Why uncertainty matters: the deterministic optimum's out-of-sample P(failure) beside the risk-aware "
      "optima at risk 0.01 / 0.05 / 0.1 on paper-07..10 and the bundled 15/20/25-waypoint scenarios, with the "
      "uncertainty preset of paper-10wp-uncertain.json");
  sub->add_option("--out", args->out, "directory for risk_tables.md / .csv and risk_frontier.png")
      ->capture_default_str();
  sub->add_option("--samples", args->samples, "K, the planning samples")->capture_default_str();
  sub->add_option("--eval-samples", args->eval_samples, "out-of-sample evaluation samples")->capture_default_str();
  sub->add_option("--time-limit", args->time_limit_s, "per planner run, seconds")->capture_default_str();
  sub->add_option("--threads", args->threads, "worker threads (default: all cores)");
  sub->add_option("--scenarios", args->scenarios, "directory of the bundled scenarios")->capture_default_str();
  sub->callback([&ctx, args] { runGuarded(ctx, "bench", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
