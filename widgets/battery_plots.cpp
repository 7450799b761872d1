// SPDX-License-Identifier: GPL-3.0-or-later
#include "battery_plots.h"

#include <QFileInfo>
#include <QString>
#include <QVector>
#include <algorithm>

#include "time_series_plot.h"

namespace pdm::gui {

QColor batteryPlotColor(int index) {
  static const QColor kPalette[] = {QColor(31, 119, 180),  QColor(214, 39, 40),   QColor(44, 160, 44),
                                    QColor(255, 127, 14),  QColor(148, 103, 189), QColor(140, 86, 75),
                                    QColor(227, 119, 194), QColor(127, 127, 127)};
  return kPalette[index % 8];
}

void plotFitCurves(TimeSeriesPlot& voltage, TimeSeriesPlot* residuals, const CellFitResult& r,
                   const std::vector<double>& lead_s) {
  voltage.clearSeries();
  if (residuals) residuals->clearSeries();
  for (std::size_t f = 0; f < r.files.size(); ++f) {
    const FileFit& ff = r.files[f];
    const double lead = f < lead_s.size() ? lead_s[f] : 0.0;
    QVector<double> t, meas, fitted, res;
    for (std::size_t i = 0; i < ff.t_s.size(); ++i) {
      t.push_back(ff.t_s[i] + lead);
      meas.push_back(ff.measured_v[i]);
      fitted.push_back(ff.fitted_v[i]);
      res.push_back(1000.0 * (ff.fitted_v[i] - ff.measured_v[i]));
    }
    const QString name = QFileInfo(QString::fromStdString(ff.file)).fileName();
    SeriesStyle points, line;
    points.color = line.color = batteryPlotColor(static_cast<int>(f));
    points.scatter = true;
    points.width_px = 3.0;
    voltage.addSeries(name, t, meas, points);
    voltage.addSeries(QString("fitted, %1 mV").arg(ff.rmse_mv, 0, 'f', 1), t, fitted, line);
    if (residuals) residuals->addSeries(name, t, res, line);
  }
  voltage.rescale();
  if (residuals) residuals->rescale();
}

void plotFadeForecast(TimeSeriesPlot& plot, const CapacityHistory& h, const AgingForecast& f) {
  plot.clearSeries();
  plot.clearMarkers();
  QVector<double> tx, ty, ax, ay, x, lo, mid, hi;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const bool training = static_cast<int>(i) < f.train;
    (training ? tx : ax).push_back(h.cycle[i]);
    (training ? ty : ay).push_back(h.capacity_ah[i]);
  }
  const int last = std::max(h.cycle.back(), f.eol_p50.value_or(h.cycle.back()) + 20);
  for (const CycleBand& b : f.predicted) {
    if (b.cycle > last) break;
    x.push_back(b.cycle);
    lo.push_back(b.p5);
    mid.push_back(b.p50);
    hi.push_back(b.p95);
  }
  plot.addBand(x, lo, hi, batteryPlotColor(0));
  SeriesStyle train, after, median;
  train.color = QColor(30, 30, 30);
  after.color = QColor(150, 150, 150);
  train.scatter = after.scatter = true;
  train.width_px = after.width_px = 4.0;
  median.color = batteryPlotColor(0);
  median.width_px = 2.0;
  plot.addSeries(QString("measured, training (%1 cycles)").arg(f.train), tx, ty, train);
  if (!ax.isEmpty()) plot.addSeries("measured, after training", ax, ay, after);
  plot.addSeries("forecast median (band: 5-95 %)", x, mid, median);
  plot.setLimitLine(f.eol_ah, QString("end of life %1 Ah").arg(f.eol_ah));
  auto cycleText = [](const std::optional<int>& c) {
    return c ? QString::number(*c) : QString("beyond horizon");
  };
  if (f.eol_p50) plot.addVerticalMarker(*f.eol_p50, "EOL p50 " + cycleText(f.eol_p50));
  if (f.eol_p5) plot.addVerticalMarker(*f.eol_p5, "p5", QColor(170, 170, 170));
  if (f.eol_p95 && *f.eol_p95 <= last) plot.addVerticalMarker(*f.eol_p95, "p95", QColor(170, 170, 170));
  plot.rescale();
}

}  // namespace pdm::gui
