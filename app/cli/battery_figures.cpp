// SPDX-License-Identifier: GPL-3.0-or-later
#include "battery_figures.h"

#ifdef PDM_HAVE_FIGURES
#include <QColor>
#include <QString>
#include <QVector>

#include "offscreen_application.h"
#include "time_series_plot.h"
#endif

namespace pdm::cli {

#ifdef PDM_HAVE_FIGURES
namespace {

const QColor kPalette[] = {QColor(31, 119, 180),  QColor(214, 39, 40),   QColor(44, 160, 44),
                           QColor(255, 127, 14),  QColor(148, 103, 189), QColor(140, 86, 75),
                           QColor(227, 119, 194), QColor(127, 127, 127)};

bool save(gui::TimeSeriesPlot& plot, const std::string& path, std::string* error) {
  plot.rescale();
  if (!plot.savePng(QString::fromStdString(path), 1000, 620)) {
    if (error) *error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace

bool drawDischargeFigure(const std::vector<DischargeCurve>& curves, const std::string& title,
                         const std::string& path, std::string* error) {
  const OffscreenApplication app;
  gui::TimeSeriesPlot plot;
  plot.setTitle(QString::fromStdString(title));
  plot.setAxisLabels("time since the load began (s)", "terminal voltage (V)");
  plot.setLegendColumns(3);
  // A measured curve and the prediction that follows it share a colour: points, then a line.
  int colour = -1;
  for (const DischargeCurve& c : curves) {
    if (c.measured || colour < 0) ++colour;
    gui::SeriesStyle s;
    s.color = kPalette[colour % 8];
    s.scatter = c.measured;
    s.width_px = c.measured ? 3.0 : 1.6;
    plot.addSeries(QString::fromStdString(c.label), QVector<double>(c.t_s.begin(), c.t_s.end()),
                   QVector<double>(c.voltage_v.begin(), c.voltage_v.end()), s);
  }
  return save(plot, path, error);
}

bool drawAgingFigure(const CapacityHistory& h, const AgingForecast& f, const std::string& title,
                     const std::string& path, std::string* error) {
  const OffscreenApplication app;
  gui::TimeSeriesPlot plot;
  plot.setTitle(QString::fromStdString(title));
  plot.setAxisLabels("cycle", "capacity (Ah)");
  QVector<double> tx, ty, ax, ay;
  for (std::size_t i = 0; i < h.size(); ++i) {
    (static_cast<int>(i) < f.train ? tx : ax).push_back(h.cycle[i]);
    (static_cast<int>(i) < f.train ? ty : ay).push_back(h.capacity_ah[i]);
  }
  // The band and median only as far as the data goes, or a little past the median's end of life.
  const int last = std::max(h.cycle.back(), f.eol_p50.value_or(h.cycle.back()) + 20);
  QVector<double> x, lo, mid, hi;
  for (const CycleBand& b : f.predicted) {
    if (b.cycle > last) break;
    x.push_back(b.cycle);
    lo.push_back(b.p5);
    mid.push_back(b.p50);
    hi.push_back(b.p95);
  }
  plot.addBand(x, lo, hi, kPalette[0]);
  gui::SeriesStyle train, after, median;
  train.color = QColor(30, 30, 30);
  train.scatter = true;
  train.width_px = 4.0;
  after.color = QColor(150, 150, 150);
  after.scatter = true;
  after.width_px = 4.0;
  median.color = kPalette[0];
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
  return save(plot, path, error);
}

#else

bool drawDischargeFigure(const std::vector<DischargeCurve>&, const std::string&, const std::string&,
                         std::string* error) {
  if (error) *error = "figures need the GUI libraries (configure with PDM_BUILD_GUI=ON)";
  return false;
}
bool drawAgingFigure(const CapacityHistory&, const AgingForecast&, const std::string&, const std::string&,
                     std::string* error) {
  if (error) *error = "figures need the GUI libraries (configure with PDM_BUILD_GUI=ON)";
  return false;
}

#endif

}  // namespace pdm::cli
