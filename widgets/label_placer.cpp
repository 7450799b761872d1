// SPDX-License-Identifier: GPL-3.0-or-later
#include "label_placer.h"

#include <algorithm>
#include <limits>

namespace pdm::gui {
namespace {

double area(const QRectF& r) {
  return r.isValid() ? r.width() * r.height() : 0.0;
}

// Length of the part of `line` inside `box` (Liang-Barsky clipping).
double lengthInside(const QLineF& line, const QRectF& box) {
  const double dx = line.dx(), dy = line.dy();
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {line.x1() - box.left(), box.right() - line.x1(), line.y1() - box.top(),
                       box.bottom() - line.y1()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return 0.0;  // parallel to this edge and outside it
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 >= t1) return 0.0;
  }
  return (t1 - t0) * line.length();
}

}  // namespace

LabelPlacer::LabelPlacer(const QRectF& bounds, QVector<QRectF> markers)
    : bounds_(bounds), taken_(std::move(markers)) {}

void LabelPlacer::keepClear(const QLineF& line, double weight_px) {
  lines_.push_back({line, weight_px});
}

double LabelPlacer::overlap(const QRectF& box) const {
  double sum = area(box) - area(box.intersected(bounds_));  // the part outside the view
  for (const QRectF& t : taken_) sum += area(box.intersected(t));
  for (const auto& [line, weight] : lines_) sum += weight * lengthInside(line, box);
  return sum;
}

QRectF LabelPlacer::place(const QPointF& c, double r, const QSizeF& size) {
  const double w = size.width(), h = size.height();
  // Diagonal positions tuck in towards the marker (they clear its circle), side ones keep a small gap.
  const QPointF corners[] = {
      {c.x() + r + 1, c.y() - r - h + 4},      // north-east
      {c.x() + r + 1, c.y() + r - 4},          // south-east
      {c.x() - r - 1 - w, c.y() - r - h + 4},  // north-west
      {c.x() - r - 1 - w, c.y() + r - 4},      // south-west
      {c.x() + r + 3, c.y() - h / 2},          // east
      {c.x() - r - 3 - w, c.y() - h / 2},      // west
      {c.x() - w / 2, c.y() - r - 2 - h},      // north
      {c.x() - w / 2, c.y() + r + 2},          // south
  };
  QVector<QRectF> boxes;
  for (const QPointF& corner : corners) boxes.push_back(QRectF(corner, size));
  return placeAmong(boxes);
}

QRectF LabelPlacer::placeAmong(const QVector<QRectF>& candidates) {
  QRectF best;
  double best_overlap = std::numeric_limits<double>::infinity();
  for (const QRectF& box : candidates) {
    const double o = overlap(box);
    if (o < best_overlap) {
      best = box;
      best_overlap = o;
      if (o <= 0.0) break;
    }
  }
  if (!candidates.isEmpty()) taken_.push_back(best);
  return best;
}

}  // namespace pdm::gui
