// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Douglas-Peucker simplification of a polyline: the fewest of its own points (first and last always kept)
// such that every dropped point lies within `tolerance` of the simplified line. Keeps the map's predicted
// tracks cheap to repaint however dense their samples. Units are the caller's; pure, thread-safe.
#include <QPointF>
#include <QVector>

namespace pdm::gui {

[[nodiscard]] QVector<QPointF> simplifyPolyline(const QVector<QPointF>& points, double tolerance);
// Distance from `p` to the polyline (to its nearest segment); infinity for an empty polyline.
[[nodiscard]] double distanceToPolyline(const QPointF& p, const QVector<QPointF>& polyline);

}  // namespace pdm::gui
