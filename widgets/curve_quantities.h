// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the curve panel plots, per plot: each quantity's name, how to read it from a trajectory sample, its
// colour when one route is shown, its line style when several are (then the colour is the route's), and
// its axis. One table, so that a band (5-95 %) under a quantity can later be looked up by the same entry.
// Constant data; any thread.
#include <QColor>
#include <QString>
#include <vector>

#include "sim/trajectory.h"

namespace pdm::gui {

struct CurveQuantity {
  QString name;                              // "SoC": the legend's text
  double (*value)(const TrajectorySample&);  // the sample's value in the plot's unit
  QColor single_color;                       // with one route: one colour per quantity
  bool dashed = false, dotted = false;       // with several routes: one line style per quantity
  bool right_axis = false;
  int band = -1;  // its pdm::BandQuantity under uncertainty (the 5-95 % band and the median)
};

// Indexed like CurvePanel::PlotIndex: battery (SoC, voltage), temperatures (motors, battery), indices.
[[nodiscard]] const std::vector<std::vector<CurveQuantity>>& curveQuantities();

}  // namespace pdm::gui
