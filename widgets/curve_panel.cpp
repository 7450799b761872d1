// SPDX-License-Identifier: GPL-3.0-or-later
#include "curve_panel.h"

#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <functional>

#include "curve_quantities.h"
#include "failure_text.h"
#include "time_series_plot.h"

namespace pdm::gui {
namespace {

QVector<double> column(const Trajectory& t, const std::function<double(const TrajectorySample&)>& get) {
  QVector<double> out;
  out.reserve(static_cast<qsizetype>(t.samples.size()));
  for (const TrajectorySample& s : t.samples) out << get(s);
  return out;
}

// The key of a quantity's line style when several routes share a plot: neutral, so it reads as "this
// style" rather than as one of the routes.
const QColor kStyleKey(70, 70, 70);
// The band's colour is the curve's, this translucent (over several overlapping bands the data stays
// visible); the median is thinner than the nominal curve.
constexpr int kBandAlpha = 45;
constexpr double kMedianWidth_px = 0.9;
// Events of two routes this close in time are the same event (the simulator's own "same time").
constexpr double kSameEvent_s = 1e-6;

// One row of legend up to six entries; more (bands and several routes on the index plot) wrap into two
// rows rather than squeeze their names.
int legendColumns(int entries) {
  constexpr int kOneRow = 6;
  return entries <= kOneRow ? entries : (entries + 1) / 2;
}

QVector<double> toQVector(const std::vector<double>& v) {
  return QVector<double>(v.begin(), v.end());
}

}  // namespace

CurvePanel::CurvePanel(QWidget* parent) : QWidget(parent) {
  auto* splitter = new QSplitter(Qt::Vertical, this);
  for (int i = 0; i < kPlotCount; ++i) {
    auto* plot = new TimeSeriesPlot(splitter);
    plot->setObjectName(QStringLiteral("curvePlot%1").arg(i));
    plots_.push_back(plot);
    splitter->addWidget(plot);
    connect(plot, &TimeSeriesPlot::xRangeChanged, this, &CurvePanel::syncTimeAxes);
    plot->setSideMargins(66, 66);  // one time axis for all three
  }
  plots_[kBatteryPlot]->setTitle(tr("Battery"));
  plots_[kBatteryPlot]->setAxisLabels(tr("mission time (s)"), tr("state of charge"),
                                      tr("terminal voltage (V)"));
  plots_[kTemperaturePlot]->setTitle(tr("Temperatures"));
  plots_[kTemperaturePlot]->setAxisLabels(tr("mission time (s)"), tr("temperature (°C)"));
  plots_[kIndexPlot]->setTitle(tr("Energy and health indices"));
  plots_[kIndexPlot]->setAxisLabels(tr("mission time (s)"), tr("index"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter);
  clear();
}

void CurvePanel::setMotorTempLimit(double limit_c) {
  motor_limit_c_ = limit_c;
  plots_[kTemperaturePlot]->setLimitLine(limit_c, tr("motor limit %1 °C").arg(limit_c, 0, 'g', 3));
}

void CurvePanel::clear() {
  setCurves({});
}

void CurvePanel::setCurves(const std::vector<CurveSet>& curves) {
  curves_ = curves.size();
  for (TimeSeriesPlot* p : plots_) {
    p->clearSeries();
    p->clearMarkers();
  }
  setMotorTempLimit(motor_limit_c_);

  // One route: a colour per quantity, each series in the legend. Several: the route's colour, the
  // quantity's line style, and a legend of one row (the styles, then the routes) instead of one entry per
  // series, which took a third of each plot with three routes.
  const auto& quantities = curveQuantities();
  const bool single = curves.size() == 1;
  bool any_bands = false;
  for (const CurveSet& c : curves) {
    const QVector<double> t = column(c.trajectory, [](const TrajectorySample& s) { return s.t_s; });
    if (c.bands) {
      any_bands = true;
      const QVector<double> bt = toQVector(c.bands->t_s);
      for (int p = 0; p < kPlotCount; ++p)
        for (const CurveQuantity& q : quantities[static_cast<std::size_t>(p)]) {
          if (q.band < 0) continue;
          const Band& b = c.bands->band(static_cast<BandQuantity>(q.band));
          QColor fill = single ? q.single_color : c.color;
          fill.setAlpha(kBandAlpha);
          plots_[static_cast<std::size_t>(p)]->addBand(bt, toQVector(b.p5), toQVector(b.p95), fill, q.right_axis);
          SeriesStyle median;
          median.color = single ? q.single_color : c.color;
          median.dashed = !single && q.dashed;
          median.dotted = !single && q.dotted;
          median.right_axis = q.right_axis;
          median.width_px = kMedianWidth_px;
          median.in_legend = false;
          plots_[static_cast<std::size_t>(p)]->addSeries(c.label + QLatin1Char(' ') + q.name + tr(" median"), bt,
                                                         toQVector(b.p50), median);
        }
      SeriesStyle alive;
      alive.color = single ? QColor(60, 60, 60) : c.color;
      alive.dotted = true;
      alive.width_px = 2.0;
      alive.in_legend = single;
      plots_[kIndexPlot]->addSeries(single ? tr("still flying") : c.label + tr(" still flying"), bt,
                                    toQVector(c.bands->alive_fraction), alive);
    }
    for (int p = 0; p < kPlotCount; ++p) {
      for (const CurveQuantity& q : quantities[static_cast<std::size_t>(p)]) {
        SeriesStyle style;
        style.color = single ? q.single_color : c.color;
        style.dashed = !single && q.dashed;
        style.dotted = !single && q.dotted;
        style.right_axis = q.right_axis;
        style.width_px = single ? 1.8 : 1.5;
        style.in_legend = single;
        const QString name = single ? q.name : c.label + QLatin1Char(' ') + q.name;
        plots_[static_cast<std::size_t>(p)]->addSeries(name, t, column(c.trajectory, q.value), style);
      }
    }
  }
  for (int p = 0; p < kPlotCount; ++p) {
    TimeSeriesPlot* plot = plots_[static_cast<std::size_t>(p)];
    const auto& plot_quantities = quantities[static_cast<std::size_t>(p)];
    // With bands: a key for the band and the median (and, on the index plot, the alive fraction).
    int band_keys = 0;
    if (any_bands) {
      SeriesStyle band_key;
      band_key.color = QColor(150, 150, 150, 110);
      band_key.width_px = 7.0;
      plot->addLegendEntry(tr("5–95 %"), band_key);
      SeriesStyle median_key;
      median_key.color = kStyleKey;
      median_key.width_px = kMedianWidth_px;
      plot->addLegendEntry(tr("median"), median_key);
      band_keys = 2;
      if (p == kIndexPlot && !single) {
        SeriesStyle alive_key;
        alive_key.color = kStyleKey;
        alive_key.dotted = true;
        alive_key.width_px = 2.0;
        plot->addLegendEntry(tr("still flying"), alive_key);
        ++band_keys;
      }
    }
    if (single) {
      const int alive = any_bands && p == kIndexPlot ? 1 : 0;
      plot->setLegendColumns(legendColumns(static_cast<int>(plot_quantities.size()) + band_keys + alive));
      continue;
    }
    for (const CurveQuantity& q : plot_quantities) {
      SeriesStyle key;
      key.color = kStyleKey;
      key.dashed = q.dashed;
      key.dotted = q.dotted;
      key.width_px = 1.5;
      plot->addLegendEntry(q.name, key);
    }
    for (const CurveSet& c : curves) {
      SeriesStyle key;
      key.color = c.color;
      key.width_px = 4.0;
      plot->addLegendEntry(c.label, key);
    }
    plot->setLegendColumns(legendColumns(static_cast<int>(plot_quantities.size() + curves.size()) + band_keys));
  }
  addEventMarkers(curves);
  for (TimeSeriesPlot* p : plots_) p->rescale();
  plots_[kBatteryPlot]->setYRange(0.0, 1.05);
  plots_[kIndexPlot]->setYRange(0.0, 1.05);
}

void CurvePanel::addEventMarkers(const std::vector<CurveSet>& curves) {
  // Every route's waypoint arrivals and failure in its colour (one route: in grey); an event that several
  // routes share at the same time (the flight before the fault, a common first leg) once, in grey.
  struct Mark {
    const TrajectoryEvent* event;
    std::size_t route;
    int routes = 1;  // how many of the curves have it
  };
  std::vector<Mark> marks;
  for (std::size_t k = 0; k < curves.size(); ++k)
    for (const TrajectoryEvent& e : curves[k].trajectory.events) {
      auto same = std::find_if(marks.begin(), marks.end(), [&](const Mark& m) {
        return m.event->type == e.type && m.event->id == e.id && m.event->reason == e.reason &&
               std::abs(m.event->t_s - e.t_s) < kSameEvent_s;
      });
      if (same != marks.end() && same->route != k)
        ++same->routes;
      else if (same == marks.end())
        marks.push_back({&e, k});
    }
  const QColor shared(120, 120, 120);
  const auto onsets = std::count_if(marks.begin(), marks.end(), [](const Mark& m) {
    return m.event->type == TrajectoryEvent::Type::FaultOnset;
  });
  for (const Mark& m : marks) {
    const TrajectoryEvent& e = *m.event;
    const QColor own = curves.size() == 1 || m.routes > 1 ? shared : curves[m.route].color;
    QString label;
    QColor color = own;
    switch (e.type) {
      case TrajectoryEvent::Type::WaypointReached:
        label = QString::number(e.id);
        break;
      case TrajectoryEvent::Type::FaultOnset:
        label = onsets > 1 ? tr("fault, motor %1").arg(e.id) : tr("fault");  // several faults: which one
        color = QColor(213, 40, 0);
        break;
      case TrajectoryEvent::Type::Failure:
        label = failureReasonText(e.reason);
        color = curves.size() == 1 ? QColor(190, 30, 30) : own;
        break;
    }
    for (TimeSeriesPlot* p : plots_) p->addVerticalMarker(e.t_s, label, color);
  }
}

void CurvePanel::syncTimeAxes(double lower, double upper) {
  if (syncing_) return;
  syncing_ = true;
  for (TimeSeriesPlot* p : plots_) p->setXRange(lower, upper);
  syncing_ = false;
}

}  // namespace pdm::gui
