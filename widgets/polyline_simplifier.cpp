// SPDX-License-Identifier: GPL-3.0-or-later
#include "polyline_simplifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace pdm::gui {
namespace {

double segmentDistance(const QPointF& p, const QPointF& a, const QPointF& b) {
  const QPointF ab = b - a, ap = p - a;
  const double len2 = QPointF::dotProduct(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(QPointF::dotProduct(ap, ab) / len2, 0.0, 1.0) : 0.0;
  const QPointF d = ap - ab * t;
  return std::hypot(d.x(), d.y());
}

}  // namespace

QVector<QPointF> simplifyPolyline(const QVector<QPointF>& points, double tolerance) {
  const qsizetype n = points.size();
  if (n <= 2 || !(tolerance > 0.0)) return points;
  std::vector<char> keep(static_cast<std::size_t>(n), 0);
  keep.front() = keep.back() = 1;
  // An explicit stack: a dense track of 10^5 samples must not recurse that deep.
  std::vector<std::pair<qsizetype, qsizetype>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [first, last] = stack.back();
    stack.pop_back();
    double worst = -1.0;
    qsizetype at = -1;
    for (qsizetype i = first + 1; i < last; ++i) {
      const double d = segmentDistance(points[i], points[first], points[last]);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (at < 0 || worst <= tolerance) continue;
    keep[static_cast<std::size_t>(at)] = 1;
    stack.push_back({first, at});
    stack.push_back({at, last});
  }
  QVector<QPointF> out;
  for (qsizetype i = 0; i < n; ++i)
    if (keep[static_cast<std::size_t>(i)]) out << points[i];
  return out;
}

double distanceToPolyline(const QPointF& p, const QVector<QPointF>& polyline) {
  if (polyline.isEmpty()) return std::numeric_limits<double>::infinity();
  if (polyline.size() == 1) return std::hypot(p.x() - polyline[0].x(), p.y() - polyline[0].y());
  double best = std::numeric_limits<double>::infinity();
  for (qsizetype i = 1; i < polyline.size(); ++i)
    best = std::min(best, segmentDistance(p, polyline[i - 1], polyline[i]));
  return best;
}

}  // namespace pdm::gui
