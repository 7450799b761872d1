// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>

#include "bench_battery_results.h"
#include "bench_runner.h"

namespace pdm::cli {
namespace {

// ProgPy's estimate_params (Nelder-Mead) on B0005 cycle 1, as recorded in docs/battery.md: it could not be
// run here, so it is the one figure of these tables not measured in the same run.
constexpr double kProgPySeconds = 561.0;

std::string opt(const std::optional<double>& v, const char* format = "%.1f") {
  return v ? tableNumber(*v, format) : std::string("-");
}
std::string optCycle(const std::optional<int>& c, const char* none = "not reached") {
  return c ? std::to_string(*c) : std::string(none);
}
std::string timeCell(const PredictionRow& r) {
  return opt(r.predicted_s, "%.0f") + " vs " + opt(r.measured_s, "%.0f") + " s (" +
         (r.timeErrorPercent() ? tableNumber(*r.timeErrorPercent(), "%+.2f") + " %" : std::string("-")) + ")";
}

}  // namespace

void writeBatteryTablesMarkdown(const BatteryBenchResults& r, std::ostream& out) {
  out << "## The bundled cell against the fit of cycle 1\n\n"
         "RMSE from the second loaded row while both curves are above 3.0 V; time to 3.0 V since the load "
         "began, "
         "predicted vs measured.\n\n"
         "| cell | cycle | model | RMSE (mV) | time to 3.0 V |\n|---|---|---|---|---|\n";
  for (const auto& p : r.bundled_vs_fitted)
    out << "| " << p.cell << " | " << p.cycle << " | " << p.model << " | " << tableNumber(p.rmse_mv, "%.1f")
        << " | " << timeCell(p) << " |\n";
  out << "\n## Fit on cycle k, predict cycle k + 25\n\n"
         "\"+ aging\": the fit of cycle k with the capacity of k + 25 forecast from cycles 1..k (capacity "
         "fraction f) "
         "and the resistance trend of the fits of cycles 1, 11, 21, ... up to k (factor r).\n\n"
         "| cell | fit of cycle | predicted cycle | model | f | r | capacity of the predicted cycle: "
         "forecast (5-95 %) vs "
         "measured (Ah) | RMSE (mV) | time to 3.0 V |\n"
         "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : r.aged)
    out << "| " << p.cell << " | " << p.fit_cycle << " | " << p.cycle << " | " << p.model << " | "
        << tableNumber(p.capacity_fraction, "%.3f") << " | " << tableNumber(p.resistance_factor, "%.3f")
        << " | " << opt(p.forecast_ah, "%.3f") << " (" << opt(p.forecast_p5_ah, "%.3f") << "-"
        << opt(p.forecast_p95_ah, "%.3f") << ") vs " << opt(p.measured_ah, "%.3f") << " | "
        << tableNumber(p.rmse_mv, "%.1f") << " | " << timeCell(p) << " |\n";
  out << "\n## Aging forecast from the first N cycles\n\n"
         "End of life: the first cycle below the threshold. MAE: |median - measured| over the later cycles "
         "of the "
         "data; inside: the share of those cycles whose measured capacity lies in the 5-95 % band.\n\n"
         "| cell | N | EOL (Ah) | p5 | p50 | p95 | actual | p50 - actual | MAE (mAh) | inside 5-95 % |\n"
         "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& a : r.aging) {
    const std::string err = a.p50 && a.actual ? tableNumber(*a.p50 - *a.actual, "%+.0f") : std::string("-");
    out << "| " << a.cell << " | " << a.train << " | " << a.eol_ah << " | "
        << optCycle(a.p5, "beyond horizon") << " | " << optCycle(a.p50, "beyond horizon") << " | "
        << optCycle(a.p95, "beyond horizon") << " | " << optCycle(a.actual, "not in the data") << " | " << err
        << " | " << tableNumber(1000.0 * a.p50_mae_ah, "%.1f") << " | "
        << tableNumber(100.0 * a.inside_fraction, "%.0f") << " % |\n";
  }
  out << "\n## The fits: time and evaluations (one core)\n\n"
         "| cell | cycle | rows | RMSE (mV) | simulations | iterations | wall (s) | CPU (s) | converged | Rs "
         "+ Rcp0 "
         "(ohm) | qMax (Ah) |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<double> cpu;
  for (const auto& f : r.fits) {
    cpu.push_back(f.cpu_s);
    out << "| " << f.cell << " | " << f.cycle << " | " << f.rows << " | " << tableNumber(f.rmse_mv, "%.2f")
        << " | " << f.evaluations << " | " << f.iterations << " | " << tableNumber(f.wall_s, "%.2f") << " | "
        << tableNumber(f.cpu_s, "%.2f") << " | " << (f.converged ? "yes" : "no") << " | "
        << tableNumber(f.resistance_ohm, "%.4f") << " | " << tableNumber(f.capacity_ah, "%.3f") << " |\n";
  }
  if (!r.fits.empty()) {
    const FitRow& first = r.fits.front();
    out << "\nThe fit of " << first.cell << " cycle " << first.cycle << ": "
        << tableNumber(first.cpu_s, "%.2f") << " s of CPU, " << first.evaluations
        << " simulated discharges; ProgPy's estimate_params on the same data "
        << "(recorded, not run here): " << kProgPySeconds << " s and 1400 simulations, "
        << tableNumber(kProgPySeconds / std::max(first.cpu_s, 1e-9), "%.0f")
        << " x longer. Median CPU over the " << r.fits.size() << " fits: " << tableNumber(median(cpu), "%.2f")
        << " s.\n";
  }
}

void writeBatteryTablesCsv(const BatteryBenchResults& r, std::ostream& out) {
  out << "table,cell,model,fit_cycle,cycle,rmse_mv,predicted_s,measured_s,time_error_pct,capacity_fraction,"
         "resistance_factor,forecast_ah,measured_ah\n";
  auto prediction = [&](const char* table, const PredictionRow& p) {
    out << table << ',' << p.cell << ',' << p.model << ',' << p.fit_cycle << ',' << p.cycle << ','
        << tableNumber(p.rmse_mv, "%.3f") << ',' << opt(p.predicted_s, "%.2f") << ','
        << opt(p.measured_s, "%.2f") << ','
        << (p.timeErrorPercent() ? tableNumber(*p.timeErrorPercent(), "%.3f") : "-") << ','
        << tableNumber(p.capacity_fraction, "%.4f") << ',' << tableNumber(p.resistance_factor, "%.4f") << ','
        << opt(p.forecast_ah, "%.4f") << ',' << opt(p.measured_ah, "%.4f") << '\n';
  };
  for (const auto& p : r.bundled_vs_fitted) prediction("bundled_vs_fitted", p);
  for (const auto& p : r.aged) prediction("aged", p);
  out << "\ntable,cell,train,eol_ah,p5,p50,p95,actual,p50_mae_ah,inside_fraction\n";
  for (const auto& a : r.aging)
    out << "aging," << a.cell << ',' << a.train << ',' << a.eol_ah << ',' << optCycle(a.p5, "") << ','
        << optCycle(a.p50, "") << ',' << optCycle(a.p95, "") << ',' << optCycle(a.actual, "") << ','
        << tableNumber(a.p50_mae_ah, "%.5f") << ',' << tableNumber(a.inside_fraction, "%.3f") << '\n';
  out << "\ntable,cell,cycle,rows,rmse_mv,evaluations,iterations,wall_s,cpu_s,converged,resistance_ohm,"
         "capacity_ah\n";
  for (const auto& f : r.fits)
    out << "fit," << f.cell << ',' << f.cycle << ',' << f.rows << ',' << tableNumber(f.rmse_mv, "%.3f") << ','
        << f.evaluations << ',' << f.iterations << ',' << tableNumber(f.wall_s, "%.3f") << ','
        << tableNumber(f.cpu_s, "%.3f") << ',' << (f.converged ? 1 : 0) << ','
        << tableNumber(f.resistance_ohm, "%.5f") << ',' << tableNumber(f.capacity_ah, "%.4f") << '\n';
}

}  // namespace pdm::cli
