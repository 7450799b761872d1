// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_battery_command.h"

#include <time.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>

#include "battery_figures.h"
#include "bench_battery_data.h"
#include "bench_battery_results.h"
#include "bench_runner.h"
#include "identification/aging_forecast.h"
#include "identification/cell_fit.h"
#include "identification/discharge_prediction.h"
#include "io/discharge_csv_reader.h"

namespace pdm::cli {
namespace {

constexpr double kLevel_v = 3.0;  // the time-to-voltage of the tables
constexpr int kAhead = 25;        // cycles between the fit and the discharge it predicts
constexpr int kTrendStep = 10;    // the resistance trend's fits: cycles 1, 11, 21, ...
constexpr int kAgingSamples = 2000;

struct Args {
  std::string data;
  std::string out = "bench-out";
  double eol_ah = 1.4;
};

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// One cell's records, its discharges read and its fits made once each.
class CellBench {
 public:
  CellBench(const CellRecords& records, BatteryBenchResults& results) : rec_(records), results_(results) {}

  [[nodiscard]] bool has(int cycle) const { return rec_.discharges.count(cycle) > 0; }
  const MeasuredDischarge& discharge(int cycle) {
    auto it = discharges_.find(cycle);
    if (it != discharges_.end()) return it->second;
    DischargeReadResult r = readDischargeCsv(rec_.discharges.at(cycle));
    if (!r.discharge) throw std::runtime_error(r.error);
    return discharges_.emplace(cycle, std::move(*r.discharge)).first->second;
  }
  const CellFitResult& fit(int cycle) {
    auto it = fits_.find(cycle);
    if (it != fits_.end()) return it->second;
    const double cpu0 = threadCpuSeconds();
    CellFitResult r = fitCell({discharge(cycle)}, {});
    FitRow row{rec_.name,
               cycle,
               r.files.front().rows,
               r.rmse_mv,
               r.evaluations,
               r.iterations,
               r.wall_s,
               threadCpuSeconds() - cpu0,
               r.converged,
               r.cell.params.Rs + r.cell.params.Rcp0,
               r.cell.params.qMax / 3600.0};
    results_.fits.push_back(row);
    std::cerr << "pdm bench battery: " << rec_.name << " cycle " << cycle << " fitted, "
              << tableNumber(r.rmse_mv) << " mV, " << r.evaluations << " simulations, "
              << tableNumber(row.cpu_s) << " s CPU\n";
    return fits_.emplace(cycle, std::move(r)).first->second;
  }
  PredictionRow predict(const BatteryCellFile& cell, const std::string& model, int fit_cycle, int cycle,
                        DischargeComparison* curve = nullptr) {
    const DischargeComparison c = compareDischarge(cell, discharge(cycle), kLevel_v);
    PredictionRow row;
    row.cell = rec_.name;
    row.model = model;
    row.fit_cycle = fit_cycle;
    row.cycle = cycle;
    row.rmse_mv = c.rmse_mv;
    row.predicted_s = c.predicted_time_s;
    row.measured_s = c.measured_time_s;
    if (curve) *curve = c;
    return row;
  }
  [[nodiscard]] const CellRecords& records() const { return rec_; }

 private:
  const CellRecords& rec_;
  BatteryBenchResults& results_;
  std::map<int, MeasuredDischarge> discharges_;
  std::map<int, CellFitResult> fits_;
};

DischargeCurve measuredCurve(const MeasuredDischarge& d, int cycle) {
  DischargeCurve c{"cycle " + std::to_string(cycle) + " measured", {}, d.voltage_v, true};
  for (double t : d.t_s) c.t_s.push_back(t + d.load_lead_s);
  return c;
}

DischargeCurve modelCurve(const DischargeComparison& p, const std::string& label, bool dashed = false) {
  DischargeCurve c{label, p.t_s, p.predicted_v, false};
  c.dashed = dashed;
  return c;
}

// Fit of the first cycle against later ones, beside the bundled cell.
void bundledVsFitted(CellBench& b, BatteryBenchResults& res, const Args& a) {
  const auto& discharges = b.records().discharges;
  const int first = discharges.begin()->first, last = discharges.rbegin()->first;
  const CellFitResult& f1 = b.fit(first);
  std::vector<DischargeCurve> curves;
  std::vector<int> targets;
  for (int c : {first + 1, 25, 50, 100, last})
    if (c > first && b.has(c) && std::find(targets.begin(), targets.end(), c) == targets.end())
      targets.push_back(c);
  DischargeComparison first_fitted, first_bundled;
  for (int c : targets) {
    DischargeComparison fitted, bundled;
    res.bundled_vs_fitted.push_back(b.predict(BatteryCellFile{}, "bundled", 0, c, &bundled));
    res.bundled_vs_fitted.push_back(
        b.predict(f1.cell, "fit of cycle " + std::to_string(first), first, c, &fitted));
    DischargeCurve m = measuredCurve(b.discharge(c), c);
    m.colour = static_cast<int>(curves.size());
    curves.push_back(m);
    if (c == targets.front()) first_fitted = fitted, first_bundled = bundled;
  }
  // The fit of cycle 1 predicts one curve for every later cycle (the same current): it cannot age.
  if (!targets.empty()) {
    DischargeCurve fitted =
        modelCurve(first_fitted, "fit of cycle " + std::to_string(first) + " (any cycle)");
    fitted.colour = 7;
    DischargeCurve bundled = modelCurve(first_bundled, "bundled cell", true);
    bundled.colour = 7;
    curves.push_back(fitted);
    curves.push_back(bundled);
  }
  std::string error;
  if (!curves.empty() && figuresAvailable() &&
      !drawDischargeFigure(
          curves, b.records().name + ": the fit of cycle " + std::to_string(first) + " on later cycles",
          a.out + "/" + b.records().name + "_cycle1_fit.png", &error))
    std::cerr << "pdm bench battery: " << error << "\n";
}

// R(c) = Rs + Rcp0 of the per-cycle fits at cycles <= k, fitted by a line; the factor from k to k + ahead.
double resistanceFactor(CellBench& b, int k) {
  std::vector<double> x, y;
  const int first = b.records().discharges.begin()->first;
  for (int c = first; c <= k; c += kTrendStep)
    if (b.has(c)) {
      x.push_back(c);
      y.push_back(b.fit(c).cell.params.Rs + b.fit(c).cell.params.Rcp0);
    }
  if (x.back() != k) {
    x.push_back(k);
    y.push_back(b.fit(k).cell.params.Rs + b.fit(k).cell.params.Rcp0);
  }
  if (x.size() < 2) return 1.0;
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  const double slope = sxx > 0 ? sxy / sxx : 0.0;
  const double at_k = my + slope * (k - mx), ahead = my + slope * (k + kAhead - mx);
  return at_k > 0 && ahead > 0 ? ahead / at_k : 1.0;
}

// Fit on k, predict k + 25: alone, and with the aging forecast's capacity and the resistance trend.
void agedPredictions(CellBench& b, BatteryBenchResults& res, const Args& a) {
  const CellRecords& rec = b.records();
  if (!rec.history) return;
  const int first = rec.discharges.begin()->first, last = rec.discharges.rbegin()->first;
  std::vector<int> ks;
  for (int k : {25, 50, 75, 100, 125, last - kAhead})
    if (b.has(k) && b.has(k + kAhead) && std::find(ks.begin(), ks.end(), k) == ks.end()) ks.push_back(k);
  std::vector<DischargeCurve> curves;
  for (int k : ks) {
    int train = 0;
    while (train < static_cast<int>(rec.history->size()) && rec.history->cycle[train] <= k) ++train;
    if (train < 3) continue;
    AgingOptions o;
    o.train = train;
    o.eol_ah = a.eol_ah;
    o.samples = kAgingSamples;
    const AgingForecast f = forecastAging(*rec.history, o);
    const auto band = std::find_if(f.predicted.begin(), f.predicted.end(),
                                   [&](const CycleBand& c) { return c.cycle == k + kAhead; });
    if (band == f.predicted.end()) continue;
    const double fraction = band->p50 / capacityAt(*rec.history, k);
    const double r = resistanceFactor(b, k);
    BatteryCellFile aged = b.fit(k).cell;
    aged.params = aged.params.withHealth(fraction, r);
    DischargeComparison with, without;
    PredictionRow r1 =
        b.predict(b.fit(first).cell, "fit of cycle " + std::to_string(first), first, k + kAhead);
    PredictionRow rk = b.predict(b.fit(k).cell, "fit of cycle k", k, k + kAhead, &without);
    PredictionRow ra = b.predict(aged, "fit of cycle k + aging", k, k + kAhead, &with);
    ra.capacity_fraction = fraction;
    ra.resistance_factor = r;
    for (PredictionRow* p : {&r1, &rk, &ra}) {
      p->forecast_ah = band->p50;
      p->forecast_p5_ah = band->p5;
      p->forecast_p95_ah = band->p95;
      p->measured_ah = capacityAt(*rec.history, k + kAhead);
      res.aged.push_back(*p);
    }
    curves.push_back(measuredCurve(b.discharge(k + kAhead), k + kAhead));
    curves.push_back(modelCurve(with, "fit of " + std::to_string(k) + " + aging"));
  }
  std::string error;
  if (!curves.empty() && figuresAvailable() &&
      !drawDischargeFigure(curves,
                           rec.name + ": cycle k + 25 from the fit of cycle k with the aging forecast",
                           a.out + "/" + rec.name + "_aged_prediction.png", &error))
    std::cerr << "pdm bench battery: " << error << "\n";
}

void agingForecasts(const CellRecords& rec, BatteryBenchResults& res, const Args& a) {
  if (!rec.history) return;
  const CapacityHistory& h = *rec.history;
  for (int n : {40, 60, 80}) {
    if (n >= static_cast<int>(h.size())) continue;
    AgingOptions o;
    o.train = n;
    o.eol_ah = a.eol_ah;
    o.samples = kAgingSamples;
    const AgingForecast f = forecastAging(h, o);
    AgingRow row{rec.name, n, a.eol_ah, f.eol_p5, f.eol_p50, f.eol_p95, firstCycleBelow(h, a.eol_ah)};
    int later = 0, inside = 0;
    for (std::size_t i = static_cast<std::size_t>(n); i < h.size(); ++i) {
      const auto band = std::find_if(f.predicted.begin(), f.predicted.end(),
                                     [&](const CycleBand& c) { return c.cycle == h.cycle[i]; });
      if (band == f.predicted.end()) continue;
      ++later;
      row.p50_mae_ah += std::abs(band->p50 - h.capacity_ah[i]);
      if (h.capacity_ah[i] >= band->p5 && h.capacity_ah[i] <= band->p95) ++inside;
    }
    if (later) row.p50_mae_ah /= later, row.inside_fraction = static_cast<double>(inside) / later;
    res.aging.push_back(row);
    std::string error;
    if (figuresAvailable() &&
        !drawAgingFigure(h, f, rec.name + ": capacity forecast from " + std::to_string(n) + " cycles",
                         a.out + "/" + rec.name + "_fade_" + std::to_string(n) + ".png", &error))
      std::cerr << "pdm bench battery: " << error << "\n";
  }
}

int run(const Args& a) {
  const std::string data = a.data.empty() ? defaultBatteryDataDir() : a.data;
  if (data.empty()) {
    std::cerr << "pdm bench battery: no --data DIR given and no default folder of measured cells here (set "
                 "PDM_BATTERY_DATA or pass --data; docs/battery.md describes the layout)\n";
    return kExitBadInput;
  }
  std::string error;
  const std::vector<CellRecords> cells = findCellRecords(data, &error);
  if (cells.empty()) {
    std::cerr << "pdm bench battery: " << error << "\n";
    return kExitBadInput;
  }
  for (const CellRecords& c : cells)
    if (!c.history_error.empty())
      std::cerr << "pdm bench battery: " << c.history_error << " (no aging for it)\n";
  auto tables = openBenchTables(a.out, "battery_tables");
  if (!tables) return kExitBadInput;
  BatteryBenchResults res;
  try {
    for (const CellRecords& c : cells) {
      CellBench b(c, res);
      bundledVsFitted(b, res, a);
      agedPredictions(b, res, a);
      agingForecasts(c, res, a);
    }
  } catch (const std::exception& e) {
    std::cerr << "pdm bench battery: " << e.what() << "\n";
    return kExitBadInput;
  }
  writeBatteryTablesMarkdown(res, tables->md);
  writeBatteryTablesCsv(res, tables->csv);
  writeBatteryTablesMarkdown(res, std::cout);
  std::cerr << "pdm bench battery: wrote " << a.out << "/battery_tables.{md,csv}"
            << (figuresAvailable() ? " and the figures" : " (no figures: built without the GUI libraries)")
            << "\n";
  return kExitOk;
}

}  // namespace

void addBenchBatteryCommand(CLI::App& bench, CommandContext& ctx) {
  auto args = std::make_shared<Args>();
  auto* sub = bench.add_subcommand("battery",
                                   "The battery fit and the aging forecast against measured cells: the "
                                   "bundled cell against the fit of cycle "
                                   "1, the fit of cycle k with aging against cycle k + 25, the aging "
                                   "forecast from 40/60/80 cycles, fit times; "
                                   "battery_tables.md/.csv and PNG figures");
  sub->add_option(
         "--data", args->data,
         "folder of measured cells: <CELL>/dis_<cycle>_cap_<Ah>.csv and <CELL>_discharge.csv (default "
         "$PDM_BATTERY_DATA; NASA's PCoE records are not part of the repository)")
      ->type_name("DIR");
  sub->add_option("--out", args->out, "directory for the tables and figures")->capture_default_str();
  sub->add_option("--eol", args->eol_ah, "end-of-life capacity of the aging forecasts (Ah)")
      ->capture_default_str();
  sub->callback([&ctx, args] { runGuarded(ctx, "bench battery", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
