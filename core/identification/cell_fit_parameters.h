// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// How the battery fit sees the cell (docs/battery.md): the names being fitted mapped to an unconstrained
// vector z, so that the solver never presses against a bound (a projected step crawls). Positive parameters
// are fitted on a log scale (z = ln x: a relative step, positivity for free); a capacitance is fitted as the
// time constant of its RC pair (Cs as Rs Cs, Ccp as Rcp0 Ccp), its logarithm squeezed into [ln 1 s, ln 1e5 s]
// by a logistic function so that a fast pair cannot shrink into the integrator's error; initial_soc is
// squeezed into [0.5, 1] the same way; the C_b polynomial coefficients are fitted as they are. Immutable
// after construction, thread-safe.
#include <string>
#include <vector>

#include "io/battery_cell_file.h"

namespace pdm {

enum class FitScale { Log, TimeConstant, Linear, Soc };

class CellFitParameters {
 public:
  // Throws std::invalid_argument for an unknown name, a repeated one, or one the terminal voltage does not
  // depend on (the thermal names, VEOD, VDropoff); the message names it.
  CellFitParameters(std::vector<std::string> names, const BatteryCellFile& start);

  [[nodiscard]] int size() const { return static_cast<int>(names_.size()); }
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  [[nodiscard]] const std::vector<double>& start() const { return z0_; }
  [[nodiscard]] const std::vector<double>& step() const { return step_; }

  // The start cell with every fitted name set from z.
  [[nodiscard]] BatteryCellFile cellAt(const double* z) const;
  // The value of fitted name i in `cell` (its own units).
  [[nodiscard]] double valueOf(const BatteryCellFile& cell, int i) const;
  // Standard errors of the fitted names in their own units from the covariance of z (size() x size(),
  // row-major), by the delta method; empty when the covariance is.
  [[nodiscard]] std::vector<double> standardErrors(const BatteryCellFile& at,
                                                   const std::vector<double>& cov_z) const;

  // The names fitted when the user names none (docs/battery.md says why these).
  [[nodiscard]] static std::vector<std::string> defaultNames();
  // "qMax, CMax, ..." of every name that may be fitted, for --help and errors.
  [[nodiscard]] static std::string fittableNameList();

 private:
  struct Entry {
    FitScale scale;
    double BatteryParams::*member = nullptr;      // nullptr: initial_soc
    double BatteryParams::*resistance = nullptr;  // TimeConstant: the resistance of the pair
    int resistance_index = -1;  // TimeConstant: that resistance's index when it is fitted too
  };
  std::vector<std::string> names_;
  std::vector<Entry> entries_;
  BatteryCellFile start_;
  std::vector<double> z0_, step_;
};

}  // namespace pdm
