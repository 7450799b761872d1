// SPDX-License-Identifier: GPL-3.0-or-later
#include "battery_figures.h"

#ifdef PDM_HAVE_FIGURES
#include <QColor>
#include <QString>
#include <QVector>

#include "battery_plots.h"
#include "offscreen_application.h"
#include "time_series_plot.h"
#endif

namespace pdm::cli {

#ifdef PDM_HAVE_FIGURES
namespace {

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
  plot.setLegendColumns(4);  // even: a measured curve and its prediction stay side by side in a row
  // A measured curve and the prediction that follows it share a colour: points, then a line.
  int colour = -1;
  for (const DischargeCurve& c : curves) {
    if (c.measured || colour < 0) ++colour;
    gui::SeriesStyle s;
    s.color = gui::batteryPlotColor(c.colour >= 0 ? c.colour : colour);
    s.scatter = c.measured;
    s.dashed = c.dashed;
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
  gui::plotFadeForecast(plot, h, f);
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
