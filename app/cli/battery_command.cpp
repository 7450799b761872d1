// SPDX-License-Identifier: GPL-3.0-or-later
// `pdm battery` (docs/formats.md): a constant-current discharge of one battery to end of
// discharge, or the replay of a measured current profile (--profile), as a CSV on stdout (--csv) or a short
// summary; `pdm battery fit` and `pdm battery aging` are subcommands beside it (battery_fit_command.cpp,
// battery_aging_command.cpp).
#include "battery_command.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "battery_aging_command.h"
#include "battery_fit_command.h"
#include "identification/cell_fit.h"
#include "io/battery_cell_file.h"
#include "io/discharge_csv_reader.h"
#include "model/battery_param_names.h"
#include "model/battery_params.h"
#include "sim/battery_discharge.h"
#include "uncertainty/sample_statistics.h"
#include "uncertainty/sampled_discharge.h"

namespace pdm::cli {
namespace {

constexpr double kMaxDtS = 3600.0;

struct BatteryArgs {
  std::string params_file;
  std::string cell = "default";
  std::optional<double> current_a;
  std::string profile;
  double dt_s = 1.0;
  bool csv = false;
  std::optional<double> initial_soc;
  std::optional<int> samples;
  std::optional<double> soc_sigma;
  unsigned long long seed = 1;
  bool json = false;
};

// Thrown for bad input; the message goes to stderr and the exit code is 2.
struct BatteryBadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The default cell with the file's values (and its initial_soc) laid over it.
BatteryCellFile loadParams(const std::string& path) {
  BatteryCellLoad r = loadBatteryCellFile(path);
  if (!r.cell) throw BatteryBadInput(r.error);
  return *r.cell;
}

// Locale-independent: a comma-decimal locale must not change the CSV.
std::string formatNumber(double v, int precision) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
  return r.ec == std::errc() ? std::string(buf, r.ptr) : std::string("nan");
}

void writeCsv(std::ostream& out, const DischargeResult& result) {
  out << "t_s,voltage_v,soc\n";
  for (const auto& s : result.samples)
    out << formatNumber(s.t_s, 12) << ',' << formatNumber(s.voltage_v, 10) << ',' << formatNumber(s.soc, 10)
        << '\n';
}

void writeSummary(std::ostream& out, const BatteryArgs& args, const DischargeResult& result) {
  const auto& first = result.samples.front();
  const auto& last = result.samples.back();
  out << "pdm battery: " << (args.params_file.empty() ? "default cell" : args.params_file) << ", constant "
      << *args.current_a << " A, sampled every " << args.dt_s << " s\n";
  out << std::fixed;
  out << "  initial voltage   " << std::setprecision(4) << first.voltage_v << " V\n";
  if (result.reached_eod)
    out << "  end of discharge  " << std::setprecision(2) << result.eod_time_s << " s ("
        << std::setprecision(1) << result.eod_time_s / 60.0 << " min)\n";
  else
    out << "  end of discharge  not reached by " << std::setprecision(0) << last.t_s << " s\n";
  out << "  final voltage     " << std::setprecision(4) << last.voltage_v << " V at SoC " << last.soc << "\n";
}

// --samples: the end of discharge from a Gaussian initial SoC (mean --initial-soc, sd --soc-sigma).
int runSampled(const BatteryArgs& args, const BatteryParams& params, const DischargeOptions& options) {
  if (!args.samples || !args.soc_sigma) throw BatteryBadInput("--samples and --soc-sigma go together");
  if (*args.samples < 1 || *args.samples > 100000) throw BatteryBadInput("--samples must be in [1, 100000]");
  if (!(std::isfinite(*args.soc_sigma) && *args.soc_sigma >= 0.0)) throw BatteryBadInput("--soc-sigma must be >= 0");
  if (args.csv) throw BatteryBadInput("--csv prints one discharge; with --samples use --json or the summary");
  SampledDischarge d;
  try {
    d = sampledDischarge(params, options, *args.soc_sigma, *args.samples, args.seed);
  } catch (const std::runtime_error& e) {
    std::cerr << "pdm battery: " << e.what() << "\n";
    return kExitFailed;
  }
  const auto s = summarize(d.eod_s);
  if (args.json) {
    nlohmann::ordered_json j;
    j["eod_s"] = s ? nlohmann::ordered_json{{"mean", s->mean}, {"p5", s->p5},   {"p25", s->p25},
                                            {"p50", s->p50},   {"p75", s->p75}, {"p95", s->p95}}
                   : nlohmann::ordered_json(nullptr);
    j["samples"] = *args.samples;
    j["seed"] = args.seed;
    j["not_reached"] = d.not_reached;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "pdm battery: " << *args.samples << " discharges at " << *args.current_a << " A from SoC "
              << options.initial_soc << " +- " << *args.soc_sigma << " (seed " << args.seed << ")\n";
    if (s)
      std::cout << "  end of discharge: mean " << s->mean << " s, 5 % " << s->p5 << ", 25 % " << s->p25
                << ", median " << s->p50 << ", 75 % " << s->p75 << ", 95 % " << s->p95 << " s\n";
  }
  return d.not_reached == 0 ? kExitOk : kExitFailed;
}

// --profile: the measured current of a discharge file replayed through the cell, at the file's rows (t = 0
// at its first loaded row; the simulation starts load_lead_s earlier, as the fit's does).
int runProfile(const BatteryArgs& args, const BatteryCellFile& cell) {
  if (args.current_a) throw BatteryBadInput("--profile and --current exclude each other");
  if (args.samples || args.soc_sigma || args.json)
    throw BatteryBadInput("--profile prints the CSV (--csv) or a summary");
  DischargeReadResult read = readDischargeCsv(args.profile);
  if (!read.discharge) throw BatteryBadInput(read.error);
  for (const auto& note : read.notes) std::cerr << "pdm battery: " << note << "\n";
  const MeasuredDischarge& d = *read.discharge;
  const std::vector<double> v = simulateMeasuredDischarge(cell, d);
  if (v.empty()) {
    std::cerr << "pdm battery: the cell cannot be simulated through " << args.profile << "\n";
    return kExitFailed;
  }
  if (args.csv) {
    std::cout << "t_s,voltage_v,measured_v\n";
    for (std::size_t i = 0; i < d.size(); ++i)
      std::cout << formatNumber(d.t_s[i], 12) << ',' << formatNumber(v[i], 10) << ','
                << formatNumber(d.voltage_v[i], 10) << '\n';
    return kExitOk;
  }
  const FitWindow w = fitWindow(d, cell.params.VEOD);
  double sq = 0.0;
  for (std::size_t i = w.first; i < w.end; ++i) sq += (v[i] - d.voltage_v[i]) * (v[i] - d.voltage_v[i]);
  std::cout << "pdm battery: " << (args.params_file.empty() ? "default cell" : args.params_file)
            << " through " << args.profile << " (" << d.size() << " rows under load)\n"
            << std::fixed << std::setprecision(2) << "  RMSE against the measured voltage, rows "
            << w.first + 1 << ".." << w.end
            << " (down to VEOD): " << 1000.0 * std::sqrt(sq / std::max<std::size_t>(1, w.end - w.first))
            << " mV\n";
  return kExitOk;
}

int runBattery(const BatteryArgs& args) {
  const BatteryCellFile cell = args.params_file.empty() ? BatteryCellFile{} : loadParams(args.params_file);
  const BatteryParams& params = cell.params;
  if (!args.profile.empty()) return runProfile(args, cell);
  if (!args.current_a) throw BatteryBadInput("--current is required (amperes, discharging), or --profile FILE");
  if (!(std::isfinite(*args.current_a) && *args.current_a > 0.0))
    throw BatteryBadInput("--current must be a finite number > 0 (amperes, discharging)");
  if (!(std::isfinite(args.dt_s) && args.dt_s > 0.0 && args.dt_s <= kMaxDtS))
    throw BatteryBadInput("--dt must be in (0, 3600] seconds");

  DischargeOptions options;
  options.current_a = *args.current_a;
  options.dt_s = args.dt_s;
  options.initial_soc = cell.initial_soc;
  if (args.initial_soc) {
    if (!(*args.initial_soc > 0.0 && *args.initial_soc <= 1.0))
      throw BatteryBadInput("--initial-soc must be in (0, 1]");
    options.initial_soc = *args.initial_soc;
  }
  if (args.samples || args.soc_sigma) return runSampled(args, params, options);
  DischargeResult result;
  try {
    result = simulateConstantCurrentDischarge(params, options);
  } catch (const std::runtime_error& e) {
    std::cerr << "pdm battery: " << e.what() << "\n";
    return kExitFailed;
  }

  if (args.json)
    std::cout << nlohmann::json{{"eod_s", result.reached_eod ? nlohmann::json(result.eod_time_s)
                                                             : nlohmann::json(nullptr)}}
                     .dump(2)
              << "\n";
  else if (args.csv)
    writeCsv(std::cout, result);
  else
    writeSummary(std::cout, args, result);
  if (!result.reached_eod) {
    std::cerr << "pdm battery: no end of discharge within " << std::fixed << std::setprecision(0)
              << options.max_time_s << " s\n";
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace

void addBatteryCommand(CLI::App& app, CommandContext& ctx) {
  auto* sub = app.add_subcommand("battery",
                                 "Discharge one battery at a constant current down to end of discharge "
                                 "(Daigle et al. circuit model, docs/simulator.md#battery-and-temperatures)");
  sub->footer(
      "Exit codes: 0 end of discharge reached; 1 not reached within 1e6 s or the integration failed;\n"
      "2 bad usage or bad input (the message names the option or parameter).\n"
      "--params FILE holds a JSON object such as {\"qMax\": 15712.65, \"Rs\": 0.02}; the names are\n"
      "those of docs/simulator.md#battery-and-temperatures: " +
      batteryParamNameList() +
      ",\nand initial_soc (the SoC a discharge starts from; what `pdm battery fit -o` writes). Missing ones "
      "come\n"
      "from the default cell (docs/battery.md).\n"
      "Examples: pdm battery --current 4 --dt 10 --csv > discharge.csv\n"
      "          pdm battery --params cell.json --profile measured.csv --csv   (the fitted curve, replayed)\n"
      "Subcommands: pdm battery fit MEASURED.csv... -o CELL.json; pdm battery aging HISTORY.csv --train N "
      "--eol AH\n");
  // CLI11 binds the options to storage that must outlive parse(); the callback shares it with the app.
  auto args = std::make_shared<BatteryArgs>();
  auto* params = sub->add_option("--params", args->params_file,
                                 "JSON file of battery parameters (SI units) laid over the default cell")
                     ->type_name("FILE");
  auto* cell = sub->add_option("--cell", args->cell, "Built-in battery: 'default' (the ProgPy single cell)")
                   ->type_name("NAME")
                   ->check(CLI::IsMember({"default"}));
  params->excludes(cell);
  auto* current = sub->add_option("--current", args->current_a,
                                  "Constant discharge current in A (> 0); required "
                                  "unless --profile")
                      ->type_name("AMPS");
  sub->add_option(
         "--profile", args->profile,
         "replay the measured current of a discharge CSV (as `pdm battery fit` reads it) and print the "
         "voltage at its rows")
      ->type_name("FILE")
      ->excludes(current);
  sub->add_option("--dt", args->dt_s, "Sample period and largest integrator step in s, in (0, 3600]")
      ->type_name("SECONDS")
      ->capture_default_str();
  sub->add_flag("--csv", args->csv,
                "Print only the CSV t_s,voltage_v,soc to stdout: one row per dt from t = 0 and a last row at "
                "end of discharge");
  sub->add_option("--initial-soc", args->initial_soc,
                  "start at this SoC in (0, 1], both RC branches at rest (default 1)")
      ->type_name("S");
  sub->add_option("--samples", args->samples, "N discharges from a Gaussian initial SoC (with --soc-sigma)")
      ->type_name("N");
  sub->add_option("--soc-sigma", args->soc_sigma, "standard deviation of the initial SoC (with --samples)")
      ->type_name("SIGMA");
  sub->add_option("--seed", args->seed, "seed of the sampled SoCs")->capture_default_str();
  sub->add_flag("--json", args->json,
                "print one JSON object: eod_s (with --samples: its mean and quantiles)");
  CLI::App* fit = addBatteryFitCommand(*sub, ctx);
  CLI::App* aging = addBatteryAgingCommand(*sub, ctx);
  sub->require_subcommand(0, 1);
  sub->callback([&ctx, args, fit, aging] {
    if (fit->parsed() || aging->parsed()) return;  // they ran their own callbacks
    runGuarded(ctx, "battery", [&] { return runBattery(*args); });
  });
}

}  // namespace pdm::cli
