// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Identifies a cell's parameters from measured discharges (`pdm battery fit`, docs/battery.md,
// docs/battery.md): nonlinear least squares on the terminal voltage simulated by the CVODE cell model under
// each file's measured current, at its measured times, from the second loaded row down to VEOD; all files
// share one parameter set. Standard errors from the covariance at the solution scaled by the residual
// variance. A pure function of its inputs: deterministic, single-threaded, safe to call from any thread;
// `progress` is called on the calling thread; `control` (any thread) stops the fit.
#include <functional>
#include <string>
#include <vector>

#include "identification/measured_discharge.h"
#include "io/battery_cell_file.h"
#include "parallel/work_control.h"

namespace pdm {

struct CellFitProgress {
  int iteration = 0;
  double rmse_mv = 0.0;  // over every residual at the current point
  long evaluations = 0;  // simulated discharges so far
};

struct CellFitOptions {
  BatteryCellFile start;           // the start point; names not fitted keep these values
  std::vector<std::string> names;  // empty: CellFitParameters::defaultNames()
  // Ta from the files' temperature before the load (their mean), when they have a temperature column.
  bool ambient_from_data = true;
  // When qMax is fitted, first scale the start's qMax, CMax and Cbp0..Cbp3 so that it delivers the files'
  // charge down to VEOD (docs/battery.md: a start of the wrong size falls into local minima).
  bool scale_start_to_data = true;
  int max_iterations = 100;
  double rtol = 1e-7;  // CVODE relative tolerance of each simulated discharge
  // Its stop ends the fit after the current iteration (the best point is kept, `stopped`); it also hears
  // report(iteration, max_iterations) after each iteration.
  WorkControl control;
  std::function<void(const CellFitProgress&)> progress;  // each iteration's detail, on the calling thread
};

struct FileFit {
  std::string file;
  double rmse_mv = 0.0;
  int rows = 0;             // residuals of this file (rows from the second loaded one down to VEOD)
  double t_end_s = 0.0;     // s, time of the last row used, from t = 0 of the file's discharge
  std::vector<double> t_s;  // the rows used: time, measured and fitted voltage
  std::vector<double> measured_v, fitted_v;
};

struct CellFitResult {
  BatteryCellFile cell;            // the fitted cell (the start where nothing was fitted)
  std::vector<std::string> names;  // fitted, in order
  std::vector<double> std_errors;  // per name, own units; NaN when the covariance is singular
  double rmse_mv = 0.0;            // over every residual of every file
  std::vector<FileFit> files;
  long evaluations = 0;  // simulated discharges, Jacobians and covariance included
  int iterations = 0;
  double wall_s = 0.0;
  bool converged = false;
  bool stopped = false;
  std::string message;
  std::vector<std::string> notes;  // e.g. the ambient taken from the data
};

// Throws std::invalid_argument for a bad name in options.names or a file with no row above VEOD (message
// names it); std::runtime_error when the start point cannot be simulated.
[[nodiscard]] CellFitResult fitCell(const std::vector<MeasuredDischarge>& discharges,
                                    const CellFitOptions& options);

// The model's voltage for `d` at its measured times (the simulation starts load_lead_s before t = 0).
// Empty when the cell cannot be simulated there.
[[nodiscard]] std::vector<double> simulateMeasuredDischarge(const BatteryCellFile& cell,
                                                            const MeasuredDischarge& d, double rtol = 1e-8);

// Rows of `d` the fit uses: from the second loaded row to the last before the measured voltage first falls
// below `veod_v` (the first row's time since the load began is known only to within a sampling interval).
struct FitWindow {
  std::size_t first = 1, end = 1;  // [first, end)
};
[[nodiscard]] FitWindow fitWindow(const MeasuredDischarge& d, double veod_v);

}  // namespace pdm
