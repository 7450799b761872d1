// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// World (x east, y north, metres) <-> widget pixels for the map: a centre, a scale in pixels per metre and
// the widget size; y grows up in the world and down on screen. Zoom keeps the point under the cursor fixed.
// A plain value type.
#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <algorithm>
#include <cmath>

namespace pdm::gui {

class MapTransform {
 public:
  [[nodiscard]] QPointF toScreen(QPointF world) const {
    return {size_.width() / 2.0 + (world.x() - centre_.x()) * scale_,
            size_.height() / 2.0 - (world.y() - centre_.y()) * scale_};
  }
  [[nodiscard]] QPointF toWorld(QPointF screen) const {
    return {centre_.x() + (screen.x() - size_.width() / 2.0) / scale_,
            centre_.y() - (screen.y() - size_.height() / 2.0) / scale_};
  }
  // The world rectangle visible in the widget (left/bottom, right/top).
  [[nodiscard]] QRectF visibleWorld() const {
    const QPointF a = toWorld({0.0, size_.height()}), b = toWorld({size_.width(), 0.0});
    return QRectF(a, b).normalized();
  }
  [[nodiscard]] double scale() const { return scale_; }  // pixels per metre
  [[nodiscard]] QPointF centre() const { return centre_; }
  [[nodiscard]] QSizeF size() const { return size_; }

  void setSize(QSizeF size) { size_ = size; }
  void setCentre(QPointF c) { centre_ = c; }
  void setScale(double pixels_per_m) { scale_ = std::clamp(pixels_per_m, kMinScale, kMaxScale); }
  void panBy(QPointF pixels) { centre_ -= QPointF(pixels.x() / scale_, -pixels.y() / scale_); }
  void zoomAt(QPointF screen, double factor) {
    const QPointF before = toWorld(screen);
    setScale(scale_ * factor);
    const QPointF after = toWorld(screen);
    centre_ += before - after;
  }
  // Shows `world` whole with `margin_px` to spare on every side.
  void fit(const QRectF& world, double margin_px) {
    centre_ = world.center();
    // At least 10 m across: an orienteering instance in its own small units (Chao's diamond is 14 across)
    // still fills the view; a lone waypoint is held by kMaxScale.
    const double w = std::max(world.width(), 10.0), h = std::max(world.height(), 10.0);
    const double sx = std::max(1.0, size_.width() - 2 * margin_px) / w;
    const double sy = std::max(1.0, size_.height() - 2 * margin_px) / h;
    setScale(std::min(sx, sy));
  }

  static constexpr double kMinScale = 1e-4;  // 10 km per pixel
  static constexpr double kMaxScale = 20.0;  // 5 cm per pixel

 private:
  QSizeF size_{800, 600};
  QPointF centre_{0, 0};
  double scale_ = 0.05;
};

}  // namespace pdm::gui
