// SPDX-License-Identifier: GPL-3.0-or-later
#include "marker_label_layout.h"

#include <QLineF>
#include <algorithm>
#include <numeric>
#include <vector>

#include "label_placer.h"

namespace pdm::gui {
namespace {

constexpr double kGap_px = 2.0;  // between a label and its own line
constexpr double kLineWeight_px =
    20.0;  // a label across another marker's line costs as much as this much overlap

}  // namespace

QVector<QRectF> layOutMarkerLabels(const QRectF& area, const QVector<double>& line_x_px,
                                   const QVector<QSizeF>& label_sizes) {
  const int n = static_cast<int>(std::min(line_x_px.size(), label_sizes.size()));
  QVector<QRectF> out(n);
  LabelPlacer placer(area, {});
  for (int i = 0; i < n; ++i)
    placer.keepClear(QLineF(line_x_px[i], area.top(), line_x_px[i], area.bottom()), kLineWeight_px);
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return line_x_px[a] < line_x_px[b]; });
  for (int i : order) {
    const QSizeF size = label_sizes[i];
    if (size.isEmpty()) continue;
    QVector<QRectF> candidates;
    for (int row = 0; row < kMarkerLabelRows; ++row) {
      const double top = area.top() + 1.0 + row * size.height();
      candidates.push_back(QRectF(QPointF(line_x_px[i] + kGap_px, top), size));
      candidates.push_back(QRectF(QPointF(line_x_px[i] - kGap_px - size.width(), top), size));
    }
    out[i] = placer.placeAmong(candidates);
  }
  return out;
}

}  // namespace pdm::gui
