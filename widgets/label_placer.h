// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Places the map's waypoint labels so that they do not cover each other or the waypoint markers: each label
// takes the first of eight positions around its marker (north-east first, where it always was) that
// overlaps nothing placed so far, crosses none of the lines to keep clear (the chosen route) and stays inside
// the view, else the position that does so least. Callers with other shapes to label (the plots' time
// markers) give their own candidate boxes. Greedy in the callers' order; screen pixels. A plain value; GUI
// thread.
#include <QLineF>
#include <QRectF>
#include <QVector>

namespace pdm::gui {

class LabelPlacer {
 public:
  // `bounds`: the visible area (a box reaching outside counts as overlap); `markers`: the waypoint markers,
  // which no label should cover.
  LabelPlacer(const QRectF& bounds, QVector<QRectF> markers);

  // A line no label should cross; each pixel of it under a box costs as much as a `weight_px` tall strip of
  // covered label.
  void keepClear(const QLineF& line, double weight_px = 8.0);

  // The box of `size` beside the marker of radius `marker_radius` at `anchor`; it is taken from now on.
  QRectF place(const QPointF& anchor, double marker_radius, const QSizeF& size);
  // The first of `candidates` (in order of preference) that overlaps nothing, else the one that overlaps
  // least; it is taken from now on. Empty candidates give an empty box.
  QRectF placeAmong(const QVector<QRectF>& candidates);

 private:
  [[nodiscard]] double overlap(const QRectF& box) const;

  QRectF bounds_;
  QVector<QRectF> taken_;
  QVector<std::pair<QLineF, double>> lines_;
};

}  // namespace pdm::gui
