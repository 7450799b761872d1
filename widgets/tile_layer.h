// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The offline map background: PNG tiles from a slippy-tile directory ({z}/{x}/{y}.png, Web Mercator; see
// slippy_tile_math.h) drawn under the local map. For each visible tile its Web Mercator corners go to
// lat/lon and through the scenario's LocalFrame (core geodesy, anchored at home) to local metres, and the
// image is drawn into that rectangle of the view. The zoom follows the view's metres per pixel among the
// levels present in the directory; missing tiles are not drawn. Images are read from disk on first use and
// kept in a bounded cache (missing ones remembered too). GUI thread only.
#include <QCache>
#include <QImage>
#include <QString>
#include <vector>

#include "io/geodesy.h"
#include "map_transform.h"
#include "slippy_tile_math.h"

class QPainter;

namespace pdm::gui {

class TileLayer {
 public:
  // Reads the zoom levels present (numeric subfolders); "" or a folder without levels: no tiles.
  void setDirectory(const QString& directory);
  [[nodiscard]] const QString& directory() const { return directory_; }
  [[nodiscard]] const std::vector<int>& zoomLevels() const { return zoom_levels_; }
  [[nodiscard]] bool hasTiles() const { return !zoom_levels_.empty(); }

  // The zoom paint() uses for this view, -1 without tiles.
  [[nodiscard]] int zoomFor(const MapTransform& t, const LocalFrame& frame) const;
  // Draws every visible tile present; returns how many were drawn.
  int paint(QPainter& p, const MapTransform& t, const LocalFrame& frame);

  // More visible tiles than this (a far zoom-out past the coarsest level) and none are drawn: the map
  // stays responsive and would show only a blur anyway.
  static constexpr int kMaxTilesPerPaint = 400;

 private:
  const QImage* image(const TileId& id);

  QString directory_;
  std::vector<int> zoom_levels_;
  QCache<QString, QImage> cache_{64 * 1024};  // cost in KiB: about 64 MiB of decoded tiles
};

}  // namespace pdm::gui
