// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One predicted ground track on the map: the simulator's x, y samples of a route after the fault (the same
// prediction as its curves), in the route's colour, with its point of no return when it has one. Local
// frame: x east, y north, metres from home. Under uncertainty also where its failed samples ended. Plain
// data.
#include <QColor>
#include <QPointF>
#include <QVector>
#include <optional>

namespace pdm::gui {

struct MapTrack {
  QVector<QPointF> points;  // in time order
  QColor color;
  bool chosen = false;               // the chosen route's: drawn last and thickest
  std::optional<QPointF> no_return;  // the point of no return, if the route has one
  double no_return_t_s = 0.0;        // its mission time
  QVector<QPointF> failures;         // under uncertainty: where the route's failed samples ended
};

}  // namespace pdm::gui
