// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The colours that tie one route together across the map, the candidate list and the curves: row 0 is the
// initial route, row 1 the best candidate, then the ranked others (the Okabe-Ito colour-blind-safe set).
// Pure functions.
#include <QColor>
#include <array>

namespace pdm::gui {

inline constexpr int kInitialRouteRow = 0;

[[nodiscard]] inline QColor routeColor(int row) {
  static constexpr std::array<QRgb, 6> kRanked = {
      qRgb(0, 158, 115),    // bluish green: the best route
      qRgb(0, 114, 178),    // blue
      qRgb(230, 159, 0),    // orange
      qRgb(204, 121, 167),  // reddish purple
      qRgb(86, 180, 233),   // sky blue
      qRgb(213, 94, 0),     // vermillion
  };
  if (row <= kInitialRouteRow) return QColor(90, 90, 90);
  return QColor(kRanked[static_cast<std::size_t>(row - 1) % kRanked.size()]);
}

}  // namespace pdm::gui
