// SPDX-License-Identifier: GPL-3.0-or-later
#include "predict_command.h"

#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "io/number_text.h"
#include "mission/replanning_problem.h"
#include "no_return_report.h"
#include "parallel/worker_pool.h"
#include "prediction_json.h"
#include "scenario_argument.h"
#include "uncertainty/monte_carlo_predictor.h"
#include "uncertainty/risk_point_of_no_return.h"
#include "uncertainty/sample_problem.h"
#include "uncertainty/unscented_predictor.h"

namespace pdm::cli {
namespace {

struct PredictArgs {
  std::string scenario;
  std::string route;
  std::string routes_file;
  bool initial = false;
  std::optional<int> samples;
  std::optional<unsigned long long> seed;
  std::string method = "mc";
  std::optional<int> threads;
  std::optional<double> risk;
  std::string csv;
  bool json = false;
  bool no_return = false;
};

void printHuman(const PredictionSummary& p, const std::string& what) {
  const bool ut = p.method == PredictionMethod::Unscented;
  std::cout << what << " (" << predictionMethodName(p.method) << ", " << p.samples
            << (ut ? " sigma points" : " samples") << ", seed " << p.seed << ")\n";
  if (p.failures)
    std::cout << "  P(failure) " << *p.p_failure << " (" << *p.failures << " of " << p.samples
              << ", 95 % upper bound " << *p.p_failure_upper << "; allowed at risk " << p.risk << ": "
              << *p.allowed << ")\n";
  for (const auto& [reason, count] : p.failure_reasons)
    std::cout << "    " << reason << ": " << count << "\n";
  auto line = [](const char* name, const Summary& s) {
    std::cout << "  " << name << ": mean " << s.mean << ", 5 % " << s.p5 << ", median " << s.p50 << ", 95 % "
              << s.p95 << "\n";
  };
  line("reward", p.reward);
  line("SoC at the end", p.soc_end);
  line("hottest motor (C)", p.max_motor_temp_c);
  line("duration (s)", p.duration_s);
  line("margin", p.margin);
  if (p.failure_time_s) line("time of failure (s)", *p.failure_time_s);
}

// What `pdm predict` read from its arguments and its scenario.
struct PredictInputs {
  std::optional<Scenario> scenario;
  std::vector<std::vector<int>> routes;  // after the fault (or from take-off for the initial route)
  UncertaintySettings settings;
  int samples = 0;
  double risk = 0.0;
  std::uint64_t seed = 0;
  int threads = 1;
  std::shared_ptr<const ReplanningProblem> nominal;  // the problem the samples start from
  std::string what;                                  // how the human summary names the route
};

// One route's prediction: the statistics, the curves (with --csv) and the point of no return (--no-return).
struct RoutePredictionResult {
  PredictionSummary summary;
  std::optional<BandedCurves> curves;
  std::optional<PointOfNoReturn> no_return;
};

// The routes of --route and --routes (each checked against the scenario); false after printing what is wrong,
// naming the flag, or the file and line.
bool readRoutes(const PredictArgs& a, const Scenario& scenario, std::vector<std::vector<int>>& routes) {
  auto addRoute = [&](const std::string& text, const std::string& where) {
    std::string error;
    auto r = parseRouteList(text, &error);
    if (!r) {
      std::cerr << "pdm predict: " << where << ": " << error << "\n";
      return false;
    }
    if (auto problem = routeProblem(scenario, *r)) {
      std::cerr << "pdm predict: " << where << ": " << *problem << "\n";
      return false;
    }
    routes.push_back(*r);
    return true;
  };
  if (!a.route.empty() && !addRoute(a.route, "--route")) return false;
  if (a.routes_file.empty()) return true;
  std::ifstream in(a.routes_file);
  if (!in) {
    std::cerr << "pdm predict: --routes: cannot read " << a.routes_file << "\n";
    return false;
  }
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!addRoute(line, a.routes_file + ":" + std::to_string(n))) return false;
  }
  if (routes.empty()) {
    std::cerr << "pdm predict: --routes: " << a.routes_file << " lists no route\n";
    return false;
  }
  if (!a.csv.empty()) {
    std::cerr << "pdm predict: --csv: takes one route (--route or --initial), not --routes\n";
    return false;
  }
  return true;
}

// --samples, --risk, --threads, --seed over the scenario's defaults; false after printing what is wrong.
bool readNumbers(const PredictArgs& a, PredictInputs& in) {
  in.settings = in.scenario->uncertainty.value_or(UncertaintySettings{});
  if (!in.scenario->uncertainty)
    std::cerr
        << "pdm predict: warning: the scenario has no uncertainty block: every sample is the deterministic "
           "flight\n";
  in.samples = a.samples.value_or(in.settings.samples);
  in.risk = a.risk.value_or(in.settings.risk);
  in.seed = a.seed.value_or(in.scenario->simulation.seed);
  in.threads = a.threads.value_or(WorkerPool::hardwareThreads());
  if (in.samples < 1 || in.samples > 1000000) {
    std::cerr << "pdm predict: --samples: must be in [1, 1000000]\n";
    return false;
  }
  if (!(in.risk > 0.0 && in.risk < 1.0)) {
    std::cerr << "pdm predict: --risk: must be in (0, 1)\n";
    return false;
  }
  if (in.threads < 1) {
    std::cerr << "pdm predict: --threads: must be >= 1\n";
    return false;
  }
  return true;
}

// Reading: the scenario, the routes, the numbers and the problem the samples start from; nullopt after
// printing what is wrong (bad input).
std::optional<PredictInputs> readInputs(const PredictArgs& a) {
  PredictInputs in;
  in.scenario = loadScenarioOrReport(a.scenario, "predict");
  if (!in.scenario) return std::nullopt;
  if (a.method != "mc" && a.method != "ut") {
    std::cerr << "pdm predict: --method: must be mc or ut (found '" << a.method << "')\n";
    return std::nullopt;
  }
  if (!readRoutes(a, *in.scenario, in.routes) || !readNumbers(a, in)) return std::nullopt;
  const auto replanning = buildReplanningProblem(*in.scenario);
  in.nominal = replanning;
  if (in.routes.empty()) {  // the initial route, sampled from take-off
    in.nominal = takeOffProblem(*replanning);
    in.routes.push_back(
        std::vector<int>(in.scenario->initial_route.begin() + 1, in.scenario->initial_route.end()));
    in.what = "initial route from take-off";
  } else {
    in.what = "route " + idListText(in.routes.front()) +
              (replanning->fault_occurred ? " after the fault" : " from take-off");
  }
  if (a.no_return && a.method != "mc") {
    std::cerr << "pdm predict: --no-return: needs --method mc (it is a quantile over the samples)\n";
    return std::nullopt;
  }
  return in;
}

// Doing: one route's prediction by the method asked for.
RoutePredictionResult predictRoute(const PredictArgs& a, const PredictInputs& in,
                                   const std::vector<int>& route) {
  RoutePredictionResult out;
  if (a.method == "mc") {
    MonteCarloOptions o;
    o.samples = in.samples;
    o.seed = in.seed;
    o.threads = in.threads;
    o.risk = in.risk;
    o.curves = !a.csv.empty();
    MonteCarloResult r = predictMonteCarlo(in.nominal, in.settings, route, o);
    out.summary = r.summary;
    out.curves = std::move(r.curves);
  } else {
    UnscentedOptions o;
    o.threads = in.threads;
    o.risk = in.risk;
    o.curves = !a.csv.empty();
    UnscentedResult r = predictUnscented(in.nominal, in.settings, route, o);
    out.summary = r.summary;
    out.summary.seed = in.seed;
    out.curves = std::move(r.curves);
  }
  if (a.no_return) {
    RiskNoReturnOptions o;
    o.samples = in.samples;
    o.seed = in.seed;
    o.risk = in.risk;
    o.threads = in.threads;
    out.no_return = pointOfNoReturnAtRisk(in.nominal, in.settings, route, o);
  }
  return out;
}

void printNoReturn(const PointOfNoReturn& p, double risk) {
  std::cout << "  point of no return at risk " << risk << ": ";
  switch (p.kind) {
    case PointOfNoReturn::Kind::At:
      std::cout << p.t_s << " s at (" << p.x_m << ", " << p.y_m << ")\n";
      break;
    case PointOfNoReturn::Kind::Always:
      std::cout << "always (a direct return gets home from every point)\n";
      break;
    case PointOfNoReturn::Kind::Never:
      std::cout << "never\n";
      break;
  }
}

// Writing: the curves to --csv, then the JSON object (one line each with --routes) or the human summary;
// false after printing that the CSV cannot be written.
bool writeRoute(const PredictArgs& a, const PredictInputs& in, const std::vector<int>& route,
                const RoutePredictionResult& r) {
  if (r.curves) {
    std::ofstream out(a.csv, std::ios::binary);
    if (!out) {
      std::cerr << "pdm predict: --csv: cannot write " << a.csv << "\n";
      return false;
    }
    writeBandedCurvesCsv(*r.curves, out);
  }
  const bool lines = !a.routes_file.empty();
  if (a.json || lines) {
    nlohmann::ordered_json j = predictionJson(r.summary);
    if (lines) j["route"] = route;
    if (r.no_return) j["point_of_no_return"] = pointOfNoReturnJson(*r.no_return);
    std::cout << (lines ? j.dump() : j.dump(2)) << "\n";
  } else {
    printHuman(r.summary, in.what);
    if (r.no_return) printNoReturn(*r.no_return, in.risk);
  }
  return true;
}

int run(const PredictArgs& a) {
  const std::optional<PredictInputs> in = readInputs(a);
  if (!in) return kExitBadInput;
  if (a.method == "ut") {
    std::cerr << "pdm predict: the unscented transform covers the scalar Gaussian sources only";
    const UncertaintySettings& u = in->settings;
    if (u.wind.gust_sigma_mps > 0 || u.process_noise.soc_per_sqrt_s > 0 ||
        u.process_noise.temp_c_per_sqrt_s > 0)
      std::cerr << " (this scenario's gusts and process noise are left out)";
    std::cerr << "; it gives no failure probability\n";
  }
  bool all_within = true;
  for (const std::vector<int>& route : in->routes) {
    const RoutePredictionResult r = predictRoute(a, *in, route);
    all_within = all_within && r.summary.within_risk;
    if (!writeRoute(a, *in, route, r)) return kExitBadInput;
  }
  if (!a.routes_file.empty()) return kExitOk;
  return all_within ? kExitOk : kExitFailed;
}

}  // namespace

void addPredictCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<PredictArgs>();
  auto* sub = app.add_subcommand(
      "predict",
      "Predict a route under the scenario's uncertainty: Monte Carlo over N samples (P(failure) with its 95 "
      "% "
      "Clopper-Pearson bound, percentiles of reward, SoC, temperatures, duration, margin) or the unscented "
      "transform (means and spreads). Exit 0 when the failures are within the risk, 1 otherwise, 2 on bad "
      "input.");
  sub->add_option("SCENARIO", args->scenario, "scenario file (pdm-scenario JSON)")->required();
  auto* route =
      sub->add_option("--route", args->route,
                      "waypoints to fly after the fault, ending at home or a rally point, e.g. 4,8,9,1");
  auto* routes =
      sub->add_option("--routes", args->routes_file,
                      "FILE with one route per line: one JSON object per line, all on the same samples")
          ->excludes(route);
  sub->add_flag("--initial", args->initial,
                "the initial route from take-off (the default; samples start there)")
      ->excludes(route)
      ->excludes(routes);
  sub->add_option("--samples", args->samples, "N (default: the scenario's uncertainty.samples, 200)");
  sub->add_option("--seed", args->seed, "seed of the planning stream (default: simulation.seed)");
  sub->add_option("--method", args->method, "mc (Monte Carlo, the default) or ut (unscented transform)");
  sub->add_option("--threads", args->threads,
                  "worker threads (default: the machine's); results do not depend on it");
  sub->add_option("--risk", args->risk, "allowed probability of failure (default: uncertainty.risk, 0.05)");
  sub->add_option("--csv", args->csv, "write the 5/50/95 % and mean curves and the alive fraction to FILE");
  sub->add_flag("--json", args->json, "print exactly one JSON object on stdout");
  sub->add_flag(
      "--no-return", args->no_return,
      "also the point of no return at the risk level: the latest time from which a direct return gets "
      "home on all but floor(risk N) samples (--method mc; a search per sample, so slower)");
  sub->callback([&ctx, args] { runGuarded(ctx, "predict", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
