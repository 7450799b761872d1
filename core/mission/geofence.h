// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The geofence of a scenario (docs/formats.md#geofences-and-rally-points-geofence-rally_points, docs/formats.md): inclusion and exclusion zones,
// polygons and circles, in the scenario's local frame (x east, y north, metres from home), and the margin
// by which the predicted ground track must keep inside every inclusion zone and outside every exclusion
// zone. Plain value types; mission/fence_geometry.h answers the geometric questions.
#include <vector>

namespace pdm {

struct FencePoint {
  double x_m = 0.0;
  double y_m = 0.0;
  bool operator==(const FencePoint&) const = default;
};

struct FencePolygon {
  bool inclusion = false;          // true: the track must stay inside; false: a no-fly zone
  std::vector<FencePoint> points;  // >= 3, a simple polygon in either orientation, not closed (last != first)
  bool operator==(const FencePolygon&) const = default;
};

struct FenceCircle {
  bool inclusion = false;
  double x_m = 0.0;
  double y_m = 0.0;
  double radius_m = 0.0;  // > 0
  bool operator==(const FenceCircle&) const = default;
};

struct Geofence {
  double margin_m =
      0.0;  // >= 0: how far inside an inclusion zone and outside an exclusion zone the track keeps
  std::vector<FencePolygon> polygons;
  std::vector<FenceCircle> circles;
  [[nodiscard]] bool empty() const { return polygons.empty() && circles.empty(); }
  bool operator==(const Geofence&) const = default;
};

}  // namespace pdm
