// SPDX-License-Identifier: GPL-3.0-or-later
#include "tile_layer.h"

#include <QDir>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace pdm::gui {
namespace {

constexpr int kMaxZoom = 24;  // deeper folders are not tile levels (and 2^z would overflow an int soon)

QPointF screenOf(const TileLatLon& ll, const MapTransform& t, const LocalFrame& frame) {
  const LocalPoint local = frame.toLocal(ll.lat_deg, ll.lon_deg, frame.home().alt_amsl_m);
  return t.toScreen({local.x_m, local.y_m});
}

}  // namespace

void TileLayer::setDirectory(const QString& directory) {
  if (directory == directory_) return;
  directory_ = directory;
  zoom_levels_.clear();
  cache_.clear();
  if (directory.isEmpty()) return;
  for (const QString& name : QDir(directory).entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
    bool numeric = false;
    const int z = name.toInt(&numeric);
    if (numeric && z >= 0 && z <= kMaxZoom) zoom_levels_.push_back(z);
  }
  std::sort(zoom_levels_.begin(), zoom_levels_.end());
}

int TileLayer::zoomFor(const MapTransform& t, const LocalFrame& frame) const {
  return SlippyTileMath::bestZoom(1.0 / t.scale(), frame.home().lat_deg, zoom_levels_);
}

int TileLayer::paint(QPainter& p, const MapTransform& t, const LocalFrame& frame) {
  const int z = zoomFor(t, frame);
  if (z < 0) return 0;
  // The tile range from the four corners of the view: the local frame is not aligned with the Mercator
  // grid far from home, so every corner counts.
  const QRectF world = t.visibleWorld();
  int x0 = 1 << z, y0 = 1 << z, x1 = -1, y1 = -1;
  for (const QPointF& c : {world.topLeft(), world.topRight(), world.bottomLeft(), world.bottomRight()}) {
    const GeodeticPoint g = frame.toGeodetic(c.x(), c.y(), 0.0);
    const TileId id = SlippyTileMath::tileAt(g.lat_deg, g.lon_deg, z);
    x0 = std::min(x0, id.x);
    x1 = std::max(x1, id.x);
    y0 = std::min(y0, id.y);
    y1 = std::max(y1, id.y);
  }
  if (x1 < x0 || (x1 - x0 + 1) * (y1 - y0 + 1) > kMaxTilesPerPaint) return 0;

  p.save();
  p.setRenderHint(QPainter::SmoothPixmapTransform, true);
  int drawn = 0;
  for (int x = x0; x <= x1; ++x)
    for (int y = y0; y <= y1; ++y) {
      const QImage* img = image({z, x, y});
      if (!img) continue;
      const QPointF nw = screenOf(SlippyTileMath::latLonAt(x, y, z), t, frame);
      const QPointF se = screenOf(SlippyTileMath::latLonAt(x + 1, y + 1, z), t, frame);
      p.drawImage(QRectF(nw, se).normalized(), *img);
      ++drawn;
    }
  p.restore();
  return drawn;
}

const QImage* TileLayer::image(const TileId& id) {
  const QString path = QStringLiteral("%1/%2/%3/%4.png").arg(directory_).arg(id.z).arg(id.x).arg(id.y);
  if (QImage* cached = cache_.object(path)) return cached->isNull() ? nullptr : cached;
  auto img = std::make_unique<QImage>(path);
  // A missing or unreadable tile is cached as a null image so the disk is not asked again each repaint.
  const int cost_kib = std::max<qsizetype>(1, img->sizeInBytes() / 1024);
  QImage* raw = img.get();
  if (!cache_.insert(path, img.release(), cost_kib)) return nullptr;  // larger than the whole cache
  return raw->isNull() ? nullptr : raw;
}

}  // namespace pdm::gui
