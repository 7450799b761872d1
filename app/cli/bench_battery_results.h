// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The figures `pdm bench battery` measures (docs/battery.md, docs/benchmarks.md) and their tables: plain rows
// the command fills and bench_battery_tables.cpp writes as markdown and CSV.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace pdm::cli {

// One cell held against one measured discharge.
struct PredictionRow {
  std::string cell;
  std::string model;  // "bundled", "fit of cycle 1", "fit of cycle k", "fit of cycle k + aging"
  int fit_cycle = 0;  // 0: the bundled cell
  int cycle = 0;      // the discharge predicted
  double rmse_mv = 0.0;
  std::optional<double> predicted_s, measured_s;            // time to 3.0 V since the load began
  double capacity_fraction = 1.0, resistance_factor = 1.0;  // the health applied
  std::optional<double> forecast_ah, measured_ah;  // capacity of `cycle`: the aging forecast's p50, measured
  std::optional<double> forecast_p5_ah, forecast_p95_ah;  // the forecast's band there
  [[nodiscard]] std::optional<double> timeErrorPercent() const {
    if (!predicted_s || !measured_s) return std::nullopt;
    return 100.0 * (*predicted_s / *measured_s - 1.0);
  }
};

struct AgingRow {
  std::string cell;
  int train = 0;
  double eol_ah = 1.4;
  std::optional<int> p5, p50, p95, actual;  // cycles; nullopt: not reached (by the horizon / in the data)
  double p50_mae_ah = 0.0;                  // |p50 - measured| over the later cycles of the data
  double inside_fraction = 0.0;             // of those cycles, measured inside p5..p95
};

struct FitRow {
  std::string cell;
  int cycle = 0;
  int rows = 0;
  double rmse_mv = 0.0;
  long evaluations = 0;
  int iterations = 0;
  double wall_s = 0.0, cpu_s = 0.0;
  bool converged = false;
  double resistance_ohm = 0.0;  // Rs + Rcp0 of the fitted cell
  double capacity_ah = 0.0;     // qMax of the fitted cell
};

struct BatteryBenchResults {
  std::vector<PredictionRow> bundled_vs_fitted;  // fit of cycle 1 against cycles 2, 25, 50, 100, last
  std::vector<PredictionRow> aged;               // fit of cycle k against k + 25, with and without aging
  std::vector<AgingRow> aging;
  std::vector<FitRow> fits;
};

void writeBatteryTablesMarkdown(const BatteryBenchResults& r, std::ostream& out);
void writeBatteryTablesCsv(const BatteryBenchResults& r, std::ostream& out);

}  // namespace pdm::cli
