// SPDX-License-Identifier: GPL-3.0-or-later
#include "battery_aging_command.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "battery_figures.h"
#include "identification/aging_forecast.h"
#include "io/capacity_history_reader.h"

namespace pdm::cli {
namespace {

struct AgingArgs {
  std::string history;
  int train = 0;
  double eol_ah = 0.0;
  int horizon = 0;
  int samples = 2000;
  unsigned long long seed = 1;
  std::string png;
  bool json = false;
};

struct AgingBadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

nlohmann::ordered_json cycleOrNull(const std::optional<int>& c) {
  return c ? nlohmann::ordered_json(*c) : nlohmann::ordered_json(nullptr);
}
nlohmann::ordered_json rulOrNull(const std::optional<int>& c, int last) {
  return c ? nlohmann::ordered_json(*c - last) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json forecastJson(const AgingForecast& f) {
  nlohmann::ordered_json j;
  j["model"] = f.model;
  j["train"] = f.train;
  j["eol_ah"] = f.eol_ah;
  j["eol_cycle"] = {
      {"p5", cycleOrNull(f.eol_p5)}, {"p50", cycleOrNull(f.eol_p50)}, {"p95", cycleOrNull(f.eol_p95)}};
  j["rul_cycles"] = {{"p5", rulOrNull(f.eol_p5, f.last_train_cycle)},
                     {"p50", rulOrNull(f.eol_p50, f.last_train_cycle)},
                     {"p95", rulOrNull(f.eol_p95, f.last_train_cycle)}};
  nlohmann::ordered_json predicted = nlohmann::ordered_json::array();
  for (const CycleBand& b : f.predicted)
    predicted.push_back({{"cycle", b.cycle}, {"p5", b.p5}, {"p50", b.p50}, {"p95", b.p95}});
  j["predicted"] = std::move(predicted);
  return j;
}

std::string cycleText(const std::optional<int>& c) {
  return c ? std::to_string(*c) : "not by the horizon";
}

void printSummary(const AgingForecast& f, const std::string& file) {
  std::cout << "pdm battery aging: " << file << ", trained on " << f.train << " cycles (to cycle "
            << f.last_train_cycle << "), " << f.model << "\n"
            << std::fixed << std::setprecision(4) << "  fade rate now " << 1000.0 * f.fade_rate_p50_ah
            << " mAh/cycle (median), noise " << 1000.0 * f.noise_ah << " mAh, rate drift " << f.rate_drift
            << " per sqrt(cycle), regeneration time constant " << std::setprecision(0) << f.regen_tau_cycles
            << " cycles, " << f.rest_cycles.size() << " rests in training\n";
  std::cout << "  end of life (capacity below " << std::setprecision(3) << f.eol_ah << " Ah)"
            << (f.eol_in_training ? ", already in training" : "") << ": p5 " << cycleText(f.eol_p5)
            << ", p50 " << cycleText(f.eol_p50) << ", p95 " << cycleText(f.eol_p95) << " (horizon "
            << f.horizon_cycle << ")\n";
}

int run(const AgingArgs& a) {
  CapacityHistoryRead read = readCapacityHistoryCsv(a.history);
  if (!read.history) throw AgingBadInput(read.error);
  AgingOptions o;
  o.train = a.train;
  o.eol_ah = a.eol_ah;
  o.horizon_cycle = a.horizon;
  o.samples = a.samples;
  o.seed = a.seed;
  if (a.samples > 100000) throw AgingBadInput("--samples must be in [1, 100000]");
  if (a.horizon < 0) throw AgingBadInput("--horizon must be a cycle after the training");
  AgingForecast f;
  try {
    f = forecastAging(*read.history, o);
  } catch (const std::invalid_argument& e) {
    throw AgingBadInput(e.what());
  }
  if (!a.png.empty()) {
    std::string error;
    if (!drawAgingFigure(*read.history, f,
                         "Capacity forecast from " + std::to_string(f.train) +
                             " cycles: " + std::filesystem::path(a.history).filename().string(),
                         a.png, &error)) {
      std::cerr << "pdm battery aging: --png: " << error << "\n";
      return kExitFailed;
    }
  }
  if (a.json)
    std::cout << forecastJson(f).dump(2) << "\n";
  else
    printSummary(f, a.history);
  return kExitOk;
}

}  // namespace

CLI::App* addBatteryAgingCommand(CLI::App& battery, CommandContext& ctx) {
  auto args = std::make_shared<AgingArgs>();
  auto* sub = battery.add_subcommand("aging",
                                     "Forecast a cell's capacity from the first N cycles of its history: a "
                                     "fade-regeneration model tracked by a "
                                     "particle filter, the 5/50/95 % capacity of every later cycle and the "
                                     "end-of-life cycle (docs/battery.md)");
  sub->add_option("HISTORY", args->history, "capacity history CSV: cycle | discharge, capacity_ah | capacity")
      ->required();
  sub->add_option("--train", args->train, "rows of the history used for the fit (the first N)")->required();
  sub->add_option("--eol", args->eol_ah, "end-of-life capacity in Ah")->required()->type_name("AH");
  sub->add_option("--horizon", args->horizon, "last cycle predicted (default 3 x the history's last cycle)")
      ->type_name("CYCLE");
  sub->add_option("--samples", args->samples, "particles")->capture_default_str();
  sub->add_option("--seed", args->seed, "seed of the particle filter")->capture_default_str();
  sub->add_option("--png", args->png, "draw the history, the forecast band and the end of life")
      ->type_name("FILE");
  sub->add_flag(
      "--json", args->json,
      "print one JSON object: model, train, eol_ah, eol_cycle {p5, p50, p95}, rul_cycles {p5, p50, p95}, "
      "predicted [{cycle, p5, p50, p95}]; a quantile is null when not reached by the horizon");
  sub->footer(
      "Exit codes: 0 forecast written; 1 the figure could not be drawn; 2 bad input.\n"
      "Example: pdm battery aging B0005_discharge.csv --train 60 --eol 1.4 --png fade.png\n");
  sub->callback([&ctx, args] { runGuarded(ctx, "battery aging", [&] { return run(*args); }); });
  return sub;
}

}  // namespace pdm::cli
