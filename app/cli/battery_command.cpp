// SPDX-License-Identifier: GPL-3.0-or-later
// `pdm battery` (FORMATS.md section 3): a constant-current discharge of one battery to end of discharge,
// as a CSV on stdout (--csv) or a short summary.
#include "battery_command.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <system_error>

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
  double current_a = 0.0;
  double dt_s = 1.0;
  bool csv = false;
  std::optional<double> initial_soc;
  std::optional<int> samples;
  std::optional<double> soc_sigma;
  unsigned long long seed = 1;
  bool json = false;
};

// Thrown for bad input; the message goes to stderr and the exit code is 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The default cell with the file's values laid over it; every key is checked against the parameter table.
BatteryParams loadParams(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BadInput(path + ": cannot open the file");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // syntax errors and numbers out of range
    throw BadInput(path + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object()) throw BadInput(path + ": expected a JSON object of battery parameters");
  BatteryParams params = BatteryParams::defaultCell();
  for (const auto& [key, value] : doc.items()) {
    const BatteryParamName* entry = findBatteryParam(key);
    if (!entry)
      throw BadInput(path + ": unknown battery parameter \"" + key + "\" (known: " + batteryParamNameList() +
                     ")");
    if (!value.is_number()) throw BadInput(path + ": " + key + " must be a number");
    const double v = value.get<double>();
    if (auto error = checkBatteryParam(*entry, v); !error.empty()) throw BadInput(path + ": " + error);
    params.*entry->member = v;
  }
  if (auto error = checkBatteryParams(params); !error.empty()) throw BadInput(path + ": " + error);
  return params;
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
      << args.current_a << " A, sampled every " << args.dt_s << " s\n";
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
  if (!args.samples || !args.soc_sigma) throw BadInput("--samples and --soc-sigma go together");
  if (*args.samples < 1 || *args.samples > 100000) throw BadInput("--samples must be in [1, 100000]");
  if (!(std::isfinite(*args.soc_sigma) && *args.soc_sigma >= 0.0)) throw BadInput("--soc-sigma must be >= 0");
  if (args.csv) throw BadInput("--csv prints one discharge; with --samples use --json or the summary");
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
    j["eod_s"] = s ? nlohmann::ordered_json{{"mean", s->mean}, {"p5", s->p5}, {"p25", s->p25}, {"p50", s->p50},
                                            {"p75", s->p75}, {"p95", s->p95}}
                   : nlohmann::ordered_json(nullptr);
    j["samples"] = *args.samples;
    j["seed"] = args.seed;
    j["not_reached"] = d.not_reached;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "pdm battery: " << *args.samples << " discharges at " << args.current_a << " A from SoC "
              << options.initial_soc << " +- " << *args.soc_sigma << " (seed " << args.seed << ")\n";
    if (s)
      std::cout << "  end of discharge: mean " << s->mean << " s, 5 % " << s->p5 << ", 25 % " << s->p25
                << ", median " << s->p50 << ", 75 % " << s->p75 << ", 95 % " << s->p95 << " s\n";
  }
  return d.not_reached == 0 ? kExitOk : kExitFailed;
}

int runBattery(const BatteryArgs& args) {
  if (!(std::isfinite(args.current_a) && args.current_a > 0.0))
    throw BadInput("--current must be a finite number > 0 (amperes, discharging)");
  if (!(std::isfinite(args.dt_s) && args.dt_s > 0.0 && args.dt_s <= kMaxDtS))
    throw BadInput("--dt must be in (0, 3600] seconds");
  const BatteryParams params =
      args.params_file.empty() ? BatteryParams::defaultCell() : loadParams(args.params_file);

  DischargeOptions options;
  options.current_a = args.current_a;
  options.dt_s = args.dt_s;
  if (args.initial_soc) {
    if (!(*args.initial_soc > 0.0 && *args.initial_soc <= 1.0)) throw BadInput("--initial-soc must be in (0, 1]");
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
                                 "(Daigle et al. circuit model, SIMULATOR.md section 4)");
  sub->footer(
      "Exit codes: 0 end of discharge reached; 1 not reached within 1e6 s or the integration failed;\n"
      "2 bad usage or bad input (the message names the option or parameter).\n"
      "--params FILE holds a JSON object such as {\"qMax\": 15712.65, \"Rs\": 0.02}; the names are\n"
      "those of SIMULATOR.md section 4: " +
      batteryParamNameList() +
      ".\nMissing ones come from the default cell.\n"
      "Example: pdm battery --current 4 --dt 10 --csv > discharge.csv\n");
  // CLI11 binds the options to storage that must outlive parse(); the callback shares it with the app.
  auto args = std::make_shared<BatteryArgs>();
  auto* params = sub->add_option("--params", args->params_file,
                                 "JSON file of battery parameters (SI units) laid over the default cell")
                     ->type_name("FILE");
  auto* cell = sub->add_option("--cell", args->cell, "Built-in battery: 'default' (the ProgPy single cell)")
                   ->type_name("NAME")
                   ->check(CLI::IsMember({"default"}));
  params->excludes(cell);
  sub->add_option("--current", args->current_a, "Constant discharge current in A (> 0)")
      ->type_name("AMPS")
      ->required();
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
  sub->add_flag("--json", args->json, "print one JSON object: eod_s (with --samples: its mean and quantiles)");
  sub->callback([&ctx, args] { runGuarded(ctx, "battery", [&] { return runBattery(*args); }); });
}

}  // namespace pdm::cli
