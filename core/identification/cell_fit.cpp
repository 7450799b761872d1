// SPDX-License-Identifier: GPL-3.0-or-later
#include "identification/cell_fit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "identification/cell_fit_parameters.h"
#include "identification/least_squares.h"
#include "model/battery_model.h"
#include "model/battery_param_names.h"
#include "model/vehicle_model.h"
#include "pdm/error.h"
#include "sim/battery_discharge.h"
#include "sim/profile_discharge.h"

namespace pdm {
namespace {

// CVODE's largest step: the output times bound the steps anyway; this only keeps a long gap honest.
constexpr double kMaxStep_s = 60.0;

// The simulation's own time axis: 0 where the load began, the file's rows load_lead_s later.
struct Profile {
  std::vector<double> t_s, current_a;
  std::size_t offset = 0;  // index of the file's first row in t_s
};

Profile profileOf(const MeasuredDischarge& d, std::size_t end) {
  Profile p;
  if (d.load_lead_s > 0.0) {
    p.t_s.push_back(0.0);
    p.current_a.push_back(d.current_a.front());
    p.offset = 1;
  }
  for (std::size_t i = 0; i < end; ++i) {
    p.t_s.push_back(d.t_s[i] + d.load_lead_s);
    p.current_a.push_back(d.current_a[i]);
  }
  return p;
}

std::vector<double> simulate(const BatteryCellFile& cell, const Profile& p, double rtol) {
  if (!checkBatteryParams(cell.params).empty()) return {};
  ProfileDischargeOptions o;
  o.rtol = rtol;
  o.max_step_s = kMaxStep_s;
  o.initial_soc = cell.initial_soc;
  ProfileDischargeResult r = simulateProfileDischarge(cell.params, p.t_s, p.current_a, o);
  if (!r.ok) return {};
  r.voltage_v.erase(r.voltage_v.begin(), r.voltage_v.begin() + static_cast<long>(p.offset));
  return std::move(r.voltage_v);
}

// The rested cell's terminal voltage at the start of a discharge: the open-circuit voltage V_b.
double restVoltage(const BatteryCellFile& cell) {
  const BatteryModel model(cell.params);
  return model.terminalVoltage(model.initialState(cell.initial_soc));
}

// Charge (C) delivered from the start of `d` until its voltage first falls below veod_v (trapezoids).
double chargeToVeod(const MeasuredDischarge& d, double veod_v) {
  double q = d.load_lead_s * d.current_a.front();
  for (std::size_t i = 1; i < d.size() && d.voltage_v[i - 1] >= veod_v; ++i)
    q += 0.5 * (d.current_a[i] + d.current_a[i - 1]) * (d.t_s[i] - d.t_s[i - 1]);
  return q;
}

// The factor that makes the start cell deliver the files' mean charge to VEOD at their mean current: a start
// of the right size keeps the solver out of the local minima of a cell far larger or smaller than the data.
double chargeScale(const BatteryCellFile& cell, const std::vector<MeasuredDischarge>& ds) {
  double measured = 0.0, current = 0.0;
  for (const auto& d : ds) {
    measured += chargeToVeod(d, cell.params.VEOD) / static_cast<double>(ds.size());
    double mean = 0.0;
    for (double i : d.current_a) mean += i / static_cast<double>(d.size());
    current += mean / static_cast<double>(ds.size());
  }
  DischargeOptions o;
  o.current_a = current;
  o.dt_s = 60.0;
  o.rtol = 1e-6;
  o.initial_soc = cell.initial_soc;
  try {
    const DischargeResult r = simulateConstantCurrentDischarge(cell.params, o);
    if (!r.reached_eod || !(r.eod_time_s > 0.0)) return 1.0;
    return measured / (current * r.eod_time_s);
  } catch (const std::exception&) {
    return 1.0;
  }
}

double rms(double sum_sq, std::size_t n) {
  return n ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0;
}

}  // namespace

FitWindow fitWindow(const MeasuredDischarge& d, double veod_v) {
  FitWindow w;
  w.first = 1;
  w.end = 1;
  while (w.end < d.size() && d.voltage_v[w.end] >= veod_v) ++w.end;
  return w;
}

std::vector<double> simulateMeasuredDischarge(const BatteryCellFile& cell, const MeasuredDischarge& d,
                                              double rtol) {
  return simulate(cell, profileOf(d, d.size()), rtol);
}

namespace {

// The start cell as the options and the files make it: the ambient from the files' rest temperature, the
// charges scaled to what the files deliver (each noted in `notes`, which the report shows).
BatteryCellFile startCellFor(const std::vector<MeasuredDischarge>& discharges, const CellFitOptions& options,
                             const std::vector<std::string>& names, std::vector<std::string>& notes) {
  BatteryCellFile start = options.start;
  bool all_have_temperature = true;
  double rest_c = 0.0;
  for (const auto& d : discharges) {
    all_have_temperature = all_have_temperature && d.hasTemperature();
    rest_c += d.rest_temperature_c / static_cast<double>(discharges.size());
  }
  if (options.ambient_from_data && all_have_temperature) {
    start.params.Ta = rest_c + kCelsiusToKelvin;
    notes.push_back("Ta = " + std::to_string(rest_c) + " C from the files' temperature before the load");
  }
  if (options.scale_start_to_data && std::find(names.begin(), names.end(), "qMax") != names.end()) {
    const double f = chargeScale(start, discharges);
    if (std::isfinite(f) && f > 0.0) {
      start.params = start.params.withHealth(f, 1.0);  // the same voltage curve over f x the charge
      notes.push_back("the start cell's charges scaled by " + std::to_string(f) +
                      " to the charge the files deliver down to VEOD");
    }
  }
  return start;
}

// Each file's rows under load above VEOD, the profile simulated for them, and the residual count.
struct FitRows {
  std::vector<FitWindow> windows;
  std::vector<Profile> profiles;
  std::size_t residuals = 0;
};

FitRows fitRowsOf(const std::vector<MeasuredDischarge>& discharges, double veod_v, int parameters) {
  FitRows rows;
  for (const auto& d : discharges) {
    const FitWindow w = fitWindow(d, veod_v);
    if (w.end - w.first < 2)
      throw InputError(
          d.file, {{"", "fewer than two rows under load above VEOD = " + std::to_string(veod_v) + " V"}});
    rows.windows.push_back(w);
    rows.profiles.push_back(profileOf(d, w.end));
    rows.residuals += w.end - w.first + (std::isfinite(d.rest_voltage_v) ? 1 : 0);
  }
  if (rows.residuals <= static_cast<std::size_t>(parameters))
    throw ConfigurationError("fewer measured rows than parameters to fit", "names");
  return rows;
}

// One residual block per file: the simulated minus the measured voltage on its window, and the rest voltage
// when the file has one. The blocks borrow `discharges`, `rows`, `params` and `options`.
LeastSquaresProblem problemOf(const std::vector<MeasuredDischarge>& discharges, const FitRows& rows,
                              const CellFitParameters& params, const CellFitOptions& options) {
  LeastSquaresProblem problem;
  problem.parameters = params.size();
  problem.lower.assign(static_cast<std::size_t>(params.size()), -std::numeric_limits<double>::infinity());
  problem.upper.assign(static_cast<std::size_t>(params.size()), std::numeric_limits<double>::infinity());
  problem.step = params.step();
  for (std::size_t f = 0; f < discharges.size(); ++f) {
    const MeasuredDischarge& d = discharges[f];
    const FitWindow w = rows.windows[f];
    const Profile& p = rows.profiles[f];
    const bool rest = std::isfinite(d.rest_voltage_v);
    problem.blocks.push_back(
        {static_cast<int>(w.end - w.first) + (rest ? 1 : 0), [&, w, rest](const double* z, double* r) {
           const BatteryCellFile cell = params.cellAt(z);
           const std::vector<double> v = simulate(cell, p, options.rtol);
           if (v.empty()) return false;
           for (std::size_t i = w.first; i < w.end; ++i) r[i - w.first] = v[i] - d.voltage_v[i];
           if (rest) r[w.end - w.first] = restVoltage(cell) - d.rest_voltage_v;
           return true;
         }});
  }
  return problem;
}

// A start the simulator cannot fly would only fail inside the solver with a less useful message.
void requireSimulableStart(const LeastSquaresProblem& problem, const CellFitParameters& params,
                           std::size_t residuals) {
  std::vector<double> r0(residuals);
  std::size_t at = 0;
  for (const auto& b : problem.blocks) {
    if (!b.evaluate(params.start().data(), r0.data() + at))
      throw ConfigurationError(
          "the start cell cannot be simulated: its bulk capacitance C_b is not positive for every SoC in "
          "[0, 1]",
          "Cbp0");
    at += static_cast<std::size_t>(b.size);
  }
}

// The fitted cell's curves and errors per file and overall, and the parameters' standard errors.
void reportFit(const std::vector<MeasuredDischarge>& discharges, const FitRows& rows,
               const CellFitParameters& params, const CellFitOptions& options, const LeastSquaresSummary& s,
               CellFitResult& result) {
  const std::size_t residuals = rows.residuals;
  result.cell = params.cellAt(s.x.data());
  result.names = params.names();
  result.iterations = s.iterations;
  result.converged = s.converged;
  result.stopped = s.stopped;
  result.message = s.message;
  double total_sq = 0.0, all_sq = 0.0;  // discharge rows; and every residual (the rest rows too)
  std::size_t n_rows = 0;
  for (std::size_t f = 0; f < discharges.size(); ++f) {
    const MeasuredDischarge& d = discharges[f];
    const FitWindow w = rows.windows[f];
    const std::vector<double> v = simulate(result.cell, rows.profiles[f], options.rtol);
    FileFit ff;
    ff.file = d.file;
    ff.rows = static_cast<int>(w.end - w.first);
    ff.t_end_s = d.t_s[w.end - 1];
    double sq = 0.0;
    for (std::size_t i = w.first; i < w.end && !v.empty(); ++i) {
      ff.t_s.push_back(d.t_s[i]);
      ff.measured_v.push_back(d.voltage_v[i]);
      ff.fitted_v.push_back(v[i]);
      sq += (v[i] - d.voltage_v[i]) * (v[i] - d.voltage_v[i]);
    }
    total_sq += sq;
    n_rows += w.end - w.first;
    all_sq += sq;
    if (std::isfinite(d.rest_voltage_v)) all_sq += std::pow(restVoltage(result.cell) - d.rest_voltage_v, 2);
    ff.rmse_mv = 1000.0 * rms(sq, w.end - w.first);
    result.files.push_back(std::move(ff));
  }
  result.rmse_mv = 1000.0 * rms(total_sq, n_rows);
  // Cov z = s^2 (J^T J)^-1 with s^2 the residual variance per degree of freedom.
  std::vector<double> cov = s.covariance;
  const double dof = static_cast<double>(residuals) - params.size();
  for (double& c : cov) c *= all_sq / dof;
  result.std_errors = params.standardErrors(result.cell, cov);
  if (result.std_errors.empty())
    result.std_errors.assign(params.names().size(), std::numeric_limits<double>::quiet_NaN());
}

}  // namespace

CellFitResult fitCell(const std::vector<MeasuredDischarge>& discharges, const CellFitOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  if (discharges.empty()) throw ConfigurationError("no measured discharge to fit", "discharges");
  CellFitResult result;
  const std::vector<std::string> names =
      options.names.empty() ? CellFitParameters::defaultNames() : options.names;
  const BatteryCellFile start = startCellFor(discharges, options, names, result.notes);
  const CellFitParameters params(names, start);
  const FitRows rows = fitRowsOf(discharges, start.params.VEOD, params.size());
  const std::size_t residuals = rows.residuals;
  const LeastSquaresProblem problem = problemOf(discharges, rows, params, options);
  requireSimulableStart(problem, params, residuals);

  LeastSquaresOptions lo;
  lo.max_iterations = options.max_iterations;
  lo.on_iteration = [&](const LeastSquaresIteration& it) {
    if (options.progress)
      options.progress(
          {it.iteration, 1000.0 * std::sqrt(2.0 * it.cost / static_cast<double>(residuals)), it.evaluations});
    options.control.report(it.iteration, options.max_iterations);
    return !options.control.stopRequested();
  };
  const LeastSquaresSummary s = solveLeastSquares(problem, params.start(), lo);

  reportFit(discharges, rows, params, options, s, result);
  result.evaluations = s.evaluations + static_cast<long>(problem.blocks.size());
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace pdm
