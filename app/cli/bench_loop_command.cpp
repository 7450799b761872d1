// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_loop_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>

#include "bench_figures.h"
#include "bench_runner.h"
#include "io/number_text.h"
#include "loop/campaign_run.h"
#include "loop/flight_runner.h"
#include "loop_statistics.h"
#include "parallel/worker_pool.h"
#include "planning/planner_registry.h"
#include "scenario_argument.h"

namespace pdm::cli {
namespace {

struct LoopBenchArgs {
  std::string out = "bench-out";
  int runs = 200;
  int threads = 0;
  int samples = 100;
  int band_samples = 500;
  std::uint64_t seed = 1;
  std::string scenarios = PDM_SOURCE_DIR "/scenarios";
  std::vector<std::string> names = {"paper-10wp", "random-20wp-s1"};
  std::vector<std::string> params;  // NAME=VALUE: the DM's beam parameters (e.g. max_width=8)
  bool recompute_bands = false;     // every band in every flight, as before the sharing (for comparison)
};

struct ScenarioFigures {
  std::string name;
  std::vector<ModeStatistics> modes;  // closed loop, open loop, deterministic planner
  DetectionStatistics dx;
  std::vector<double> delays;  // sorted, for the figure
  double wall_s = 0.0;
  long bands_computed = 0, band_hits = 0;  // take-off bands: computed, and shared by another mode
  std::vector<std::pair<std::string, std::vector<FlightResult>>> flights;  // by mode, by seed
};

// One mode of the bench: its flights of seeds seed .. seed + runs - 1.
struct ModeFlights {
  std::string label;
  const Scenario* scenario = nullptr;
  FlightOptions options;
  std::vector<FlightResult> flights;
  int done = 0;
};

// Every flight of every mode on one pool, in the order of `modes` and by seed within a mode, one thread
// each; slot (mode, k) is written by its flight only, so the results do not depend on the thread count or
// on the order. One pool rather than one per mode: no core waits for a mode's last flight.
void flyModes(std::vector<ModeFlights>& modes, const LoopBenchArgs& a, int threads, const std::string& name) {
  const auto runs = static_cast<std::size_t>(a.runs);
  for (ModeFlights& m : modes) {
    m.options.dm.threads = 1;
    m.options.record_log = false;
    m.options.record_telemetry = false;
    m.flights.assign(runs, FlightResult{});
  }
  std::mutex progress;
  WorkerPool pool(threads);
  pool.parallelFor(modes.size() * runs, [&](std::size_t job) {
    ModeFlights& m = modes[job / runs];
    const std::size_t k = job % runs;
    m.flights[k] = flyMission(*m.scenario, a.seed + k, m.options);
    const std::lock_guard<std::mutex> lock(progress);
    ++m.done;
    std::string line = "\r  " + name + ":";
    for (const ModeFlights& each : modes)
      line += " " + each.label + " " + std::to_string(each.done) + "/" + std::to_string(a.runs);
    std::fprintf(stderr, "%s   ", line.c_str());
  });
  std::fprintf(stderr, "\n");
}

std::string opt(const std::optional<double>& v) {
  return v ? shortestNumber(*v) : "";
}
std::string fixed(const std::optional<double>& v, int d) {
  return v ? fixedNumber(*v, d) : "-";
}

void writeMarkdown(const std::vector<ScenarioFigures>& rows, const LoopBenchArgs& a, std::ostream& md) {
  md << "# The mission loop (`pdm bench loop`)\n\n"
     << a.runs << " truth seeds from " << a.seed << " per scenario and mode, the uncertainty preset of "
     << "paper-10wp-uncertain.json; DM: beam at the preset's risk on " << a.samples << " belief samples, "
     << a.band_samples << "-sample deviation bands; 1 Hz telemetry.";
  if (!a.params.empty()) {
    md << " Beam's parameters:";
    for (const std::string& p : a.params) md << " `" << p << "`";
    md << ".";
  }
  md << "\n\n"
     << "## DX\n\n| scenario | detected | delay p50 s | delay p95 s | delay max s | isolation | false alarms "
        "(healthy flights, hours) | SoC RMSE | efficiency abs error "
        "|\n|---|---|---|---|---|---|---|---|---|\n";
  for (const ScenarioFigures& s : rows)
    md << "| " << s.name << " | " << s.dx.detected << " / " << s.dx.faulty_flights << " | "
       << fixed(s.dx.delay_p50_s, 2) << " | " << fixed(s.dx.delay_p95_s, 2) << " | "
       << fixed(s.dx.delay_max_s, 2) << " | " << fixedNumber(s.dx.isolation_accuracy, 3) << " | "
       << s.dx.false_alarms << " (" << s.dx.healthy_flights << ", " << fixedNumber(s.dx.healthy_hours, 1)
       << " h) | " << fixedNumber(s.dx.soc_rmse_mean, 4) << " | " << fixed(s.dx.efficiency_abs_error_mean, 4)
       << " |\n";
  md << "\n## DM: closed loop, open loop (the paper's setting), deterministic planner (same seeds)\n\n"
     << "| scenario | mode | home | P(home) | lower 95 % | mean reward | replans per flight |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const ScenarioFigures& s : rows)
    for (const ModeStatistics& m : s.modes)
      md << "| " << s.name << " | " << m.mode << " | " << m.home << " / " << m.runs << " | "
         << fixedNumber(m.p_home, 3) << " | " << fixedNumber(m.p_home_lower, 3) << " | "
         << fixedNumber(m.reward_mean, 1) << " | " << fixedNumber(m.replans_per_flight, 2) << " |\n";
  md << "\n";
  for (const ScenarioFigures& s : rows)
    md << "- " << s.name << ": " << fixedNumber(s.wall_s, 0) << " s of wall time; take-off bands computed "
       << s.bands_computed << ", shared " << s.band_hits << "\n";
}

void writeCsv(const std::vector<ScenarioFigures>& rows, std::ostream& csv) {
  csv << "scenario,mode,runs,home,p_home,p_home_lower,reward_mean,replans_per_flight,detected,delay_p50_s,"
         "delay_p95_s,isolation_accuracy,healthy_flights,false_alarms,soc_rmse_mean,efficiency_abs_error_"
         "mean\n";
  for (const ScenarioFigures& s : rows)
    for (const ModeStatistics& m : s.modes)
      csv << s.name << "," << m.mode << "," << m.runs << "," << m.home << "," << shortestNumber(m.p_home)
          << "," << shortestNumber(m.p_home_lower) << "," << shortestNumber(m.reward_mean) << ","
          << shortestNumber(m.replans_per_flight) << "," << s.dx.detected << "," << opt(s.dx.delay_p50_s)
          << "," << opt(s.dx.delay_p95_s) << "," << shortestNumber(s.dx.isolation_accuracy) << ","
          << s.dx.healthy_flights << "," << s.dx.false_alarms << "," << shortestNumber(s.dx.soc_rmse_mean)
          << "," << opt(s.dx.efficiency_abs_error_mean) << "\n";
}

// Every flight, one line each (runs.csv's fields after the scenario and mode, and the waypoints visited):
// the per-seed figures behind the tables, to compare two runs flight by flight.
void writeRunsCsv(const std::vector<ScenarioFigures>& rows, std::ostream& csv) {
  csv << "scenario,mode," << kRunsCsvHeader << ",visited\n";
  for (const ScenarioFigures& s : rows)
    for (const auto& [mode, flights] : s.flights)
      for (const FlightResult& f : flights) {
        const CampaignRun r = campaignRun(f);
        std::string visited;
        for (int id : f.visited) visited += (visited.empty() ? "" : " ") + std::to_string(id);
        csv << s.name << "," << mode << "," << r.seed << "," << missionOutcomeName(r.outcome) << ","
            << shortestNumber(r.reward) << "," << shortestNumber(r.duration_s) << ","
            << opt(r.detection_delay_s) << "," << r.replans << "," << r.false_alarms << "," << visited
            << "\n";
      }
}

// The DM's beam parameters with every --param applied; false (after saying why) when one is malformed.
bool readBeamParams(const LoopBenchArgs& a, PlannerParams& beam_params) {
  for (const std::string& p : a.params) {
    const auto eq = p.find('=');
    std::optional<std::string> error;
    if (eq == std::string::npos || eq == 0) error = "expected NAME=VALUE, got '" + p + "'";
    try {
      if (!error) beam_params.set(p.substr(0, eq), p.substr(eq + 1));
    } catch (const ConfigurationError& e) {
      error = e.what();
    }
    if (error) {
      std::cerr << "pdm bench loop: --param: " << *error << " (planner beam)\n";
      return false;
    }
  }
  return true;
}

// One scenario flown in every mode on the same truth seeds (closed loop, open loop, the deterministic
// planner) and without its faults (for the false alarms), with the preset's environment and uncertainty.
ScenarioFigures flyScenario(Scenario sc, const Scenario& preset, const PlannerParams& beam_params,
                            const LoopBenchArgs& a, int threads, const std::string& name) {
  sc.environment = preset.environment;
  sc.uncertainty = preset.uncertainty;
  const auto started = std::chrono::steady_clock::now();
  FlightOptions closed;
  closed.dm.samples = a.samples;
  closed.dm.band_samples = a.band_samples;
  closed.dm.risk = preset.uncertainty->risk;
  closed.dm.params = beam_params;
  FlightOptions open = closed;
  open.open_loop = true;
  FlightOptions deterministic = closed;
  deterministic.dm.risk_aware = false;
  Scenario healthy = sc;
  healthy.faults.clear();
  // The four modes coincide until the fault: the take-off route's band is computed once per seed (the
  // open loop, which never consults the trigger, computes none).
  const auto bands = std::make_shared<BandCache>();
  if (a.recompute_bands)
    open.record_bands = true;  // which makes the open loop compute its bands again
  else
    for (FlightOptions* o : {&closed, &deterministic}) o->dm.first_band_cache = bands;
  FlightOptions healthy_options = closed;
  // The open loop first: its full-quality replanning on the exact fault is the longest flight.
  std::vector<ModeFlights> modes = {{"open loop", &sc, open, {}, 0},
                                    {"closed loop", &sc, closed, {}, 0},
                                    {"deterministic", &sc, deterministic, {}, 0},
                                    {"healthy", &healthy, healthy_options, {}, 0}};
  flyModes(modes, a, threads, name);
  const auto& o = modes[0].flights;
  const auto& c = modes[1].flights;
  const auto& d = modes[2].flights;
  const auto& h = modes[3].flights;
  ScenarioFigures s;
  s.name = name;
  s.modes = {modeStatistics("closed loop", c), modeStatistics("open loop", o),
             modeStatistics("deterministic planner", d)};
  s.band_hits = bands->hits();
  s.bands_computed = bands->computed();
  s.dx = detectionStatistics(c, h);
  for (const FlightResult& f : c)
    if (f.detection_delay_s) s.delays.push_back(*f.detection_delay_s);
  for (std::size_t m : {1, 0, 2, 3}) s.flights.emplace_back(modes[m].label, std::move(modes[m].flights));
  std::sort(s.delays.begin(), s.delays.end());
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return s;
}

// The empirical distribution of the detection delay: share of detections within x seconds. False (after
// saying why) when the figure cannot be drawn.
bool writeDelayFigure(const std::vector<ScenarioFigures>& rows, const LoopBenchArgs& a) {
  std::vector<AnytimeCurve> curves;
  for (const ScenarioFigures& s : rows) {
    AnytimeCurve cdf;
    cdf.label = s.name;
    for (std::size_t i = 0; i < s.delays.size(); ++i) {
      cdf.legs.push_back(s.delays[i]);
      cdf.best_reward.push_back(static_cast<double>(i + 1) / static_cast<double>(s.delays.size()));
    }
    curves.push_back(std::move(cdf));
  }
  std::string error;
  if (!drawCurveFigure(curves, "Detection delay after the fault's onset (1 Hz telemetry)",
                       "detection delay after onset, s", "share of faulty flights detected",
                       a.out + "/loop_detection_delay.png", &error)) {
    std::cerr << "pdm bench loop: " << error << "\n";
    return false;
  }
  return true;
}

int run(const LoopBenchArgs& a) {
  if (a.runs < 1 || a.runs > 100000 || a.samples < 1 || a.band_samples < 1) {
    std::cerr << "pdm bench loop: --runs, --samples and --band-samples must be >= 1\n";
    return kExitBadInput;
  }
  auto tables = openBenchTables(a.out, "loop_tables");
  if (!tables) return kExitBadInput;
  const auto preset = loadScenarioOrReport(a.scenarios + "/paper-10wp-uncertain.json", "bench loop");
  if (!preset) return kExitBadInput;
  const int threads = benchThreads(a.threads);
  PlannerParams beam_params = makePlannerRegistry().paramsFor("beam");
  if (!readBeamParams(a, beam_params)) return kExitBadInput;
  std::vector<ScenarioFigures> rows;
  for (const std::string& name : a.names) {
    auto sc = loadScenarioOrReport(a.scenarios + "/" + name + ".json", "bench loop");
    if (!sc) return kExitBadInput;
    rows.push_back(flyScenario(std::move(*sc), *preset, beam_params, a, threads, name));
    // Each scenario's figures as soon as it is done: a long run stopped later keeps them.
    writeMarkdown({rows.back()}, a, std::cerr);
  }
  auto& [md, csv] = *tables;
  writeMarkdown(rows, a, md);
  writeCsv(rows, csv);
  std::ofstream runs_csv(a.out + "/loop_runs.csv");
  writeRunsCsv(rows, runs_csv);
  if (!runs_csv) {
    std::cerr << "pdm bench loop: cannot write " << a.out << "/loop_runs.csv\n";
    return kExitFailed;
  }
  writeMarkdown(rows, a, std::cout);
  if (figuresAvailable() && !writeDelayFigure(rows, a)) return kExitFailed;
  std::cerr << "pdm bench loop: wrote " << a.out << "/loop_tables.{md,csv}, loop_runs.csv"
            << (figuresAvailable() ? ", loop_detection_delay.png" : "") << "\n";
  return kExitOk;
}

}  // namespace

void addBenchLoopCommand(CLI::App& bench, CommandContext& ctx) {
  auto args = std::make_shared<LoopBenchArgs>();
  auto* sub = bench.add_subcommand(
      "loop",
      "The mission loop on paper-10 and random-20wp-s1 with the uncertainty preset: detection delay, "
      "isolation, false alarms, estimation errors, and the closed loop against the open loop and the "
      "deterministic planner on the same truth seeds");
  sub->add_option("--out", args->out,
                  "directory for loop_tables.md / .csv, loop_runs.csv and loop_detection_delay.png")
      ->capture_default_str();
  sub->add_option("--runs", args->runs, "truth seeds per scenario and mode")->capture_default_str();
  sub->add_option("--seed", args->seed, "the first truth seed")->capture_default_str();
  sub->add_option("--samples", args->samples, "DM's planning samples")->capture_default_str();
  sub->add_option("--band-samples", args->band_samples, "samples of each deviation band")
      ->capture_default_str();
  sub->add_option("--threads", args->threads, "flights in parallel (default: all cores)");
  sub->add_option("--scenarios", args->scenarios, "directory of the bundled scenarios")
      ->capture_default_str();
  sub->add_option("--scenario", args->names,
                  "a bundled scenario's name (repeatable; default: paper-10wp and random-20wp-s1)");
  sub->add_flag("--recompute-bands", args->recompute_bands,
                "compute every deviation band in every flight (the take-off band once per mode, the open "
                "loop's unused ones): the same figures, slower; for comparison");
  sub->add_option("--param", args->params,
                  "NAME=VALUE: a parameter of the DM's beam planner in every mode (e.g. max_width=8)");
  sub->callback([&ctx, args] { runGuarded(ctx, "bench", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
