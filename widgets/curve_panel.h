// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The predicted curves of one or more routes against mission time, in three stacked plots sharing the time
// axis: state of charge and terminal voltage; motor and battery temperatures with the 70 C housing limit;
// energy and health indices. Markers at every route's waypoint arrivals and failure, in its colour, and at
// the fault onset; their labels are laid out clear of each other and of the marker lines.
// One route: a colour per quantity. Several: one colour per route (its map colour), one line style per
// quantity (curve_quantities.h), and per plot a one-row legend of the styles and the routes, above the data.
// Under uncertainty each curve has its 5-95 % band and median, and the index plot the alive fraction.
// Shows copies of the trajectories given; GUI thread only.
#include <QColor>
#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

#include "sim/trajectory.h"
#include "uncertainty/banded_curves.h"

namespace pdm::gui {

class TimeSeriesPlot;

struct CurveSet {
  QString label;  // e.g. "#1" or "initial"
  QColor color;
  Trajectory trajectory;  // the whole mission: before and after the fault
  // Under uncertainty (after the fault): each quantity's 5-95 % band, shaded in the curve's colour, and its
  // median (thin); the share of samples still flying on the index plot. Null: the curve alone.
  std::shared_ptr<const BandedCurves> bands = nullptr;
};

class CurvePanel : public QWidget {
  Q_OBJECT

 public:
  enum PlotIndex { kBatteryPlot = 0, kTemperaturePlot, kIndexPlot, kPlotCount };

  explicit CurvePanel(QWidget* parent = nullptr);

  void setCurves(const std::vector<CurveSet>& curves);
  void clear();
  void setMotorTempLimit(double limit_c);
  [[nodiscard]] TimeSeriesPlot* plot(int index) const { return plots_[static_cast<std::size_t>(index)]; }
  [[nodiscard]] int curveCount() const { return static_cast<int>(curves_); }

 private:
  void syncTimeAxes(double lower, double upper);
  void addEventMarkers(const std::vector<CurveSet>& curves);

  std::vector<TimeSeriesPlot*> plots_;
  double motor_limit_c_ = 70.0;
  std::size_t curves_ = 0;
  bool syncing_ = false;
};

}  // namespace pdm::gui
