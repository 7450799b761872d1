// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A cell held against a measured discharge it was not fitted on (`pdm bench battery`, docs/battery.md): the
// simulated voltage at the file's rows under its measured current, the RMSE from the second loaded row over
// the rows where both curves are still above VEOD (past the first to cross, the time error says how far it
// is off), and the time at which measured and simulated voltage first fall below a level, both since the
// load began (t + load_lead_s). Past the file's last row the simulation holds the last current, so a cell
// that outlasts the measurement still gets a time; the curve ends 5 VDropoffs below VEOD. Pure function.
#include <optional>
#include <vector>

#include "identification/measured_discharge.h"
#include "io/battery_cell_file.h"

namespace pdm {

struct DischargeComparison {
  bool ok = false;  // false: the cell cannot be simulated through this profile
  double rmse_mv = 0.0;
  int rows = 0;                           // in the RMSE
  std::optional<double> measured_time_s;  // s since the load began; nullopt: never below the level
  std::optional<double> predicted_time_s;
  std::vector<double> t_s;          // s since the load began: the file's rows, then the extension
  std::vector<double> predicted_v;  // one per t_s
};

[[nodiscard]] DischargeComparison compareDischarge(const BatteryCellFile& cell, const MeasuredDischarge& d,
                                                   double level_v = 3.0, double rtol = 1e-7);

// First time the series falls below `level` (linear interpolation between samples); nullopt when it never
// does.
[[nodiscard]] std::optional<double> firstCrossingBelow(const std::vector<double>& t,
                                                       const std::vector<double>& v, double level);

}  // namespace pdm
