// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_figures.h"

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

const QColor kColors[3] = {QColor(31, 119, 180), QColor(44, 160, 44), QColor(255, 127, 14)};

bool drawAgainstSize(const PaperBenchmark& b, bool calls, const std::string& path, std::string* error) {
  gui::TimeSeriesPlot plot;
  plot.setTitle(calls ? "Number of simulator calls (Figure 5)" : "Reward (Figure 4)");
  plot.setAxisLabels("waypoints in the scenario", calls ? "simulator calls n" : "reward R");
  QVector<double> x, bt;
  for (std::size_t i = 0; i < b.scenario_names.size(); ++i) {
    const BenchmarkRun* r = b.bt(static_cast<int>(i));
    if (!r) continue;
    x.push_back(b.waypoint_counts[i]);
    bt.push_back(calls ? static_cast<double>(r->counters.calls) : r->reward);
  }
  gui::SeriesStyle dashed;
  dashed.color = QColor(60, 60, 60);
  dashed.dashed = true;
  plot.addSeries("BT", x, bt, dashed);
  for (int t = 0; t < 3; ++t) {
    QVector<double> px, mean, sd;
    for (std::size_t i = 0; i < b.scenario_names.size(); ++i) {
      const auto runs = b.pf(static_cast<int>(i), kPaperParticleCounts[t]);
      if (runs.empty()) continue;
      std::vector<double> v;
      for (const auto* r : runs) v.push_back(calls ? static_cast<double>(r->counters.calls) : r->reward);
      const MeanStd m = meanStd(v);
      px.push_back(b.waypoint_counts[i] + 0.08 * (t - 1));   // side by side, like the paper's dots
      mean.push_back(m.mean);
      sd.push_back(m.std);
    }
    gui::SeriesStyle dots;
    dots.color = kColors[t];
    dots.scatter = true;
    dots.error_bars = sd;
    plot.addSeries(QString("PF K=%1 (mean, std)").arg(kPaperParticleCounts[t]), px, mean, dots);
  }
  plot.rescale();
  if (!plot.savePng(QString::fromStdString(path), 900, 600)) {
    if (error) *error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace

bool figuresAvailable() { return true; }

bool drawPaperFigures(const PaperBenchmark& bench, const std::string& dir, std::string* error) {
  const OffscreenApplication app;
  return drawAgainstSize(bench, false, dir + "/figure4_reward.png", error) &&
         drawAgainstSize(bench, true, dir + "/figure5_calls.png", error);
}

bool drawAnytimeFigure(const std::vector<AnytimeCurve>& curves, const std::string& title, const std::string& path,
                       std::string* error, const std::string& x_label) {
  return drawCurveFigure(curves, title, x_label, "best reward found", path, error);
}

bool drawCurveFigure(const std::vector<AnytimeCurve>& curves, const std::string& title, const std::string& x_label,
                     const std::string& y_label, const std::string& path, std::string* error) {
  const OffscreenApplication app;
  gui::TimeSeriesPlot plot;
  plot.setTitle(QString::fromStdString(title));
  plot.setAxisLabels(QString::fromStdString(x_label), QString::fromStdString(y_label));
  const QColor colors[] = {QColor(31, 119, 180), QColor(44, 160, 44), QColor(255, 127, 14), QColor(214, 39, 40),
                           QColor(148, 103, 189), QColor(140, 86, 75)};
  int i = 0;
  for (const AnytimeCurve& c : curves) {
    gui::SeriesStyle s;
    s.color = colors[i++ % 6];
    plot.addSeries(QString::fromStdString(c.label), QVector<double>(c.legs.begin(), c.legs.end()),
                   QVector<double>(c.best_reward.begin(), c.best_reward.end()), s);
  }
  plot.rescale();
  if (!plot.savePng(QString::fromStdString(path), 900, 600)) {
    if (error) *error = "cannot write " + path;
    return false;
  }
  return true;
}

bool drawFrontierFigure(const std::vector<FrontierCurve>& curves, const std::string& path, std::string* error) {
  const OffscreenApplication app;
  gui::TimeSeriesPlot plot;
  plot.setTitle("Reward against P(failure): risk-aware optima (risk 0.01, 0.05, 0.1) and the deterministic one (dot)");
  plot.setAxisLabels("out-of-sample P(failure)", "reward R");
  const QColor colors[] = {QColor(31, 119, 180), QColor(44, 160, 44), QColor(255, 127, 14), QColor(214, 39, 40),
                           QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194), QColor(127, 127, 127)};
  int i = 0;
  for (const FrontierCurve& c : curves) {
    gui::SeriesStyle s;
    s.color = colors[i++ % 8];
    QVector<double> x(c.p_failure.begin(), c.p_failure.end()), y(c.reward.begin(), c.reward.end());
    if (c.deterministic_p_failure >= 0.0) {  // the frontier runs on to the deterministic optimum
      x.push_back(c.deterministic_p_failure);
      y.push_back(c.deterministic_reward);
    }
    plot.addSeries(QString::fromStdString(c.label), x, y, s);
    if (c.deterministic_p_failure >= 0.0) {
      gui::SeriesStyle d = s;
      d.scatter = true;
      d.in_legend = false;
      d.width_px = 6.0;
      plot.addSeries(QString::fromStdString(c.label + " deterministic"), {c.deterministic_p_failure},
                     {c.deterministic_reward}, d);
    }
  }
  plot.rescale();
  if (!plot.savePng(QString::fromStdString(path), 1000, 650)) {
    if (error) *error = "cannot write " + path;
    return false;
  }
  return true;
}

#else

bool figuresAvailable() { return false; }
bool drawFrontierFigure(const std::vector<FrontierCurve>&, const std::string&, std::string* error) {
  if (error) *error = "figures need the GUI libraries (configure with PDM_BUILD_GUI=ON)";
  return false;
}
bool drawPaperFigures(const PaperBenchmark&, const std::string&, std::string* error) {
  if (error) *error = "figures need the GUI libraries (configure with PDM_BUILD_GUI=ON)";
  return false;
}
bool drawAnytimeFigure(const std::vector<AnytimeCurve>&, const std::string&, const std::string&, std::string* error,
                       const std::string&) {
  if (error) *error = "figures need the GUI libraries (configure with PDM_BUILD_GUI=ON)";
  return false;
}

bool drawCurveFigure(const std::vector<AnytimeCurve>&, const std::string&, const std::string&, const std::string&,
                     const std::string&, std::string* error) {
  if (error) *error = "figures need the GUI libraries (configure with PDM_BUILD_GUI=ON)";
  return false;
}

#endif

}  // namespace pdm::cli
