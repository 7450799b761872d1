// SPDX-License-Identifier: GPL-3.0-or-later
#include "battery_fit_command.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "identification/cell_fit.h"
#include "identification/cell_fit_parameters.h"
#include "io/atomic_file_write.h"
#include "io/battery_cell_file.h"
#include "io/discharge_csv_reader.h"
#include "model/battery_param_names.h"

namespace pdm::cli {
namespace {

struct FitArgs {
  std::vector<std::string> files;
  std::string out;
  std::string fit;
  std::string params;
  bool json = false;
  int max_iterations = 100;
  std::string residuals;
  DischargeColumns columns;
};

struct FitBadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<std::string> splitNames(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  std::string name;
  while (std::getline(s, name, ','))
    if (!name.empty()) out.push_back(name);
  return out;
}

std::string unitOf(const std::string& name) {
  if (const BatteryParamName* e = findBatteryParam(name)) return std::string(e->unit);
  return "-";
}

nlohmann::ordered_json numberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

void printSummary(const CellFitResult& r, const std::string& out) {
  std::cout << "pdm battery fit: " << r.files.size() << (r.files.size() == 1 ? " discharge" : " discharges")
            << ", RMSE " << std::fixed << std::setprecision(2) << r.rmse_mv << " mV, " << r.evaluations
            << " simulated discharges, " << r.iterations << " iterations, " << std::setprecision(2)
            << r.wall_s << " s" << (r.converged ? "" : " (NOT converged: " + r.message + ")") << "\n";
  std::cout << "  parameter          value            std error   unit\n";
  for (std::size_t i = 0; i < r.names.size(); ++i) {
    const std::string& n = r.names[i];
    const double v = n == kInitialSocName ? r.cell.initial_soc : r.cell.params.*findBatteryParam(n)->member;
    std::ostringstream line;
    line << "  " << std::left << std::setw(18) << n << std::setw(17) << std::setprecision(6)
         << std::defaultfloat << v << std::setw(12);
    if (std::isfinite(r.std_errors[i]))
      line << std::setprecision(3) << r.std_errors[i];
    else
      line << "n/a";
    line << unitOf(n);
    std::cout << line.str() << "\n";
  }
  for (const FileFit& f : r.files)
    std::cout << "  " << f.file << ": " << f.rows << " rows to " << std::fixed << std::setprecision(1)
              << f.t_end_s << " s, RMSE " << std::setprecision(2) << f.rmse_mv << " mV\n";
  std::cout << "  wrote " << out << "\n";
}

nlohmann::ordered_json fitJson(const CellFitResult& r) {
  nlohmann::ordered_json params = nlohmann::ordered_json::object(), se = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < r.names.size(); ++i) {
    const std::string& n = r.names[i];
    params[n] = n == kInitialSocName ? r.cell.initial_soc : r.cell.params.*findBatteryParam(n)->member;
    se[n] = numberOrNull(r.std_errors[i]);
  }
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const FileFit& f : r.files)
    files.push_back({{"file", f.file}, {"rmse_mv", f.rmse_mv}, {"rows", f.rows}, {"t_end_s", f.t_end_s}});
  nlohmann::ordered_json j;
  j["params"] = std::move(params);
  j["std_errors"] = std::move(se);
  j["rmse_mv"] = r.rmse_mv;
  j["files"] = std::move(files);
  j["evaluations"] = r.evaluations;
  j["wall_s"] = r.wall_s;
  return j;
}

std::string residualCsv(const CellFitResult& r) {
  std::ostringstream s;
  s << std::setprecision(10) << "file,t_s,measured_v,fitted_v,residual_mv\n";
  for (const FileFit& f : r.files)
    for (std::size_t i = 0; i < f.t_s.size(); ++i)
      s << f.file << ',' << f.t_s[i] << ',' << f.measured_v[i] << ',' << f.fitted_v[i] << ','
        << 1000.0 * (f.fitted_v[i] - f.measured_v[i]) << '\n';
  return s.str();
}

int run(const FitArgs& a) {
  std::vector<MeasuredDischarge> discharges;
  for (const std::string& file : a.files) {
    DischargeReadResult r = readDischargeCsv(file, a.columns);
    if (!r.discharge) throw FitBadInput(r.error);
    for (const auto& note : r.notes) std::cerr << "pdm battery fit: " << note << "\n";
    discharges.push_back(std::move(*r.discharge));
  }
  CellFitOptions o;
  if (!a.params.empty()) {
    BatteryCellLoad start = loadBatteryCellFile(a.params);
    if (!start.cell) throw FitBadInput(start.error);
    o.start = *start.cell;
  }
  o.names = splitNames(a.fit);
  o.max_iterations = a.max_iterations;
  if (a.max_iterations < 1 || a.max_iterations > 10000)
    throw FitBadInput("--max-iterations must be in [1, 10000]");
  CellFitResult r;
  try {
    r = fitCell(discharges, o);
  } catch (const std::invalid_argument& e) {
    throw FitBadInput(e.what());
  } catch (const std::runtime_error& e) {
    std::cerr << "pdm battery fit: " << e.what() << "\n";
    return kExitFailed;
  }
  for (const auto& note : r.notes) std::cerr << "pdm battery fit: " << note << "\n";
  if (auto failure = writeFileAtomically(writeBatteryCellText(r.cell), a.out))
    throw FitBadInput("-o: " + failure->message);
  if (!a.residuals.empty())
    if (auto failure = writeFileAtomically(residualCsv(r), a.residuals))
      throw FitBadInput("--residuals: " + failure->message);
  if (a.json)
    std::cout << fitJson(r).dump(2) << "\n";
  else
    printSummary(r, a.out);
  if (!r.converged) {
    std::cerr << "pdm battery fit: the solver did not converge (" << r.message << "); " << a.out
              << " holds the best point found\n";
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace

CLI::App* addBatteryFitCommand(CLI::App& battery, CommandContext& ctx) {
  auto args = std::make_shared<FitArgs>();
  auto* sub = battery.add_subcommand(
      "fit",
      "Identify a cell's parameters from measured discharges: Ceres least squares on the terminal voltage of "
      "the CVODE cell model under each file's measured current (docs/battery.md)");
  sub->add_option("MEASURED", args->files, "discharge CSV files, fitted jointly (one parameter set)")
      ->required()
      ->expected(1, -1);
  sub->add_option("-o,--out", args->out, "the fitted cell, a JSON object that `pdm battery --params` reads")
      ->required()
      ->type_name("CELL.json");
  sub->add_option(
         "--fit", args->fit,
         "comma-separated names to fit (default " +
             [] {
               std::string s;
               for (const auto& n : CellFitParameters::defaultNames()) s += (s.empty() ? "" : ",") + n;
               return s;
             }() +
             "; fittable: " + CellFitParameters::fittableNameList() + ")")
      ->type_name("NAMES");
  sub->add_option("--params", args->params,
                  "the start cell (as --params of `pdm battery`); default the bundled cell")
      ->type_name("START.json");
  sub->add_option("--max-iterations", args->max_iterations, "solver iterations at most")
      ->capture_default_str();
  sub->add_option("--residuals", args->residuals,
                  "write file,t_s,measured_v,fitted_v,residual_mv of the rows fitted")
      ->type_name("FILE");
  sub->add_option("--time-column", args->columns.time, "name of the time column (s)");
  sub->add_option("--current-column", args->columns.current, "name of the current column (A)");
  sub->add_option("--voltage-column", args->columns.voltage, "name of the voltage column (V)");
  sub->add_option("--temperature-column", args->columns.temperature, "name of the temperature column (C)");
  sub->add_flag("--json", args->json,
                "print one JSON object: params, std_errors, rmse_mv, files [{file, rmse_mv, rows, t_end_s}], "
                "evaluations, wall_s");
  sub->footer(
      "Columns are found by name ignoring case: time_s | t_s | time | discharge_time; current_a | current |\n"
      "current_measured (a negative discharge current is flipped, with a note); voltage_v | voltage |\n"
      "voltage_measured; optional temperature_c | temperature | temperature_measured (sets Ta). The load "
      "starts\n"
      "at the first row above half the median load current and ends before the first later row below it; "
      "the\n"
      "fit uses the rows from the second under load down to VEOD.\n"
      "Exit codes: 0 fitted; 1 the solver did not converge (the best point is written); 2 bad input (the\n"
      "message names the file, row and column).\n"
      "Example: pdm battery fit B0005/dis_1_cap_1.856.csv -o b0005.json && pdm battery --params b0005.json "
      "--current 2 --csv\n");
  sub->callback([&ctx, args] { runGuarded(ctx, "battery fit", [&] { return run(*args); }); });
  return sub;
}

}  // namespace pdm::cli
