// SPDX-License-Identifier: GPL-3.0-or-later
#include "fly_command.h"

#include <chrono>
#include <iostream>

#include "api/fly_report.h"
#include "flight_arguments.h"
#include "io/atomic_file_write.h"
#include "io/number_text.h"
#include "loop/flight_log.h"
#include "parallel/worker_pool.h"
#include "scenario_argument.h"

namespace pdm::cli {
namespace {

struct FlyArgs {
  std::string scenario;
  FlightArgs flight;
  std::string log_path, csv_path;
  std::optional<int> threads;
  bool json = false;
};

// The report's telemetry table (its columns named once, in api/fly_report.cpp) as `fly --csv`.
std::string telemetryCsv(const api::Table& t) {
  std::string out;
  for (std::size_t c = 0; c < t.names.size(); ++c) out += (c ? "," : "") + t.names[c];
  out += "\n";
  for (std::size_t k = 0; k < t.rows(); ++k) {
    for (std::size_t c = 0; c < t.columns.size(); ++c) out += (c ? "," : "") + shortestNumber(t.columns[c][k]);
    out += "\n";
  }
  return out;
}

bool writeOrReport(const std::string& text, const std::string& path, const char* flag) {
  if (auto failure = writeFileAtomically(text, path)) {
    std::cerr << "pdm fly: " << flag << ": " << failure->message << "\n";
    return false;
  }
  return true;
}

int run(const FlyArgs& a) {
  const auto scenario = loadScenarioOrReport(a.scenario, "fly");
  if (!scenario) return kExitBadInput;
  auto setup = flightSetupOrReport(a.flight, *scenario, "fly");
  if (!setup) return kExitBadInput;
  if (a.threads && *a.threads < 1) {
    std::cerr << "pdm fly: --threads: must be >= 1\n";
    return kExitBadInput;
  }
  setup->options.dm.threads = a.threads.value_or(WorkerPool::hardwareThreads());
  setup->options.record_log = !a.log_path.empty();
  setup->options.record_telemetry = !a.csv_path.empty();
  const auto started = std::chrono::steady_clock::now();
  const FlightResult r = flyMission(*scenario, setup->seed, setup->options);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (!a.log_path.empty()) {
    if (!writeOrReport(flightLogText(r.events), a.log_path, "--log")) return kExitBadInput;
  }
  const api::FlyReport report = api::flyReport(r, wall_s);
  if (!a.csv_path.empty() && !writeOrReport(telemetryCsv(report.telemetry), a.csv_path, "--csv"))
    return kExitBadInput;
  if (a.json) {
    std::cout << api::toJson(report) << "\n";
  } else {
    std::cout << "outcome " << missionOutcomeName(r.outcome) << ", reward " << r.reward << " (collected "
              << r.reward_collected << "), " << r.duration_s << " s of flight, seed " << r.seed << "\n";
    for (const DetectionRecord& d : r.detections)
      std::cout << "  detection at " << d.t_s << " s: motor " << d.motor << ", efficiency "
                << d.efficiency_estimate << (d.false_alarm ? " (false alarm)" : "") << "\n";
    if (r.detection_delay_s) std::cout << "  detection delay " << *r.detection_delay_s << " s\n";
    for (const ReplanRecord& p : r.replans)
      std::cout << "  replan at " << p.t_s << " s (" << replanReasonName(p.reason)
                << "): " << idListText(p.route) << "\n";
    std::cout << "  " << wall_s << " s of wall time\n";
  }
  return r.landed() ? kExitOk : kExitFailed;  // home, or safely at a rally point
}

}  // namespace

void addFlyCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<FlyArgs>();
  auto* sub = app.add_subcommand(
      "fly",
      "Rehearse one mission in simulation: the truth vehicle flies, DX watches its telemetry, DM replans on "
      "a "
      "detected fault and on a deviation from the predicted band. Exit 0 home, 1 failed, 2 bad input.");
  sub->add_option("SCENARIO", args->scenario, "scenario file (pdm-scenario JSON)")->required();
  sub->add_option("--planner", args->flight.planner, "DM's planner (default beam)");
  sub->add_option("--risk", args->flight.risk, "DM's allowed risk (default uncertainty.risk)");
  sub->add_option("--seed", args->flight.seed, "the truth seed (default simulation.seed)");
  sub->add_option("--param", args->flight.params,
                  "NAME=VALUE: a planner parameter, or samples=K, band_samples=N, max_calls=N, latency=wall "
                  "(the planner's wall time as latency: not reproducible), risk_aware=false (plan on the "
                  "belief's mean alone: bench loop's deterministic planner)");
  sub->add_option("--log", args->log_path, "the event log, JSON Lines (no wall-clock value in it)");
  sub->add_option("--csv", args->csv_path, "the observed telemetry, one row per sample");
  sub->add_option("--threads", args->threads,
                  "worker threads of DM's planner (results do not depend on them)");
  sub->add_flag("--json", args->json, "print exactly one JSON object on stdout");
  sub->callback([&ctx, args] { runGuarded(ctx, "fly", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
