// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The zones of a geofence (mission/geofence.h) ready for the questions the simulator and the leg planner
// ask: does a point, a straight segment or a circular arc of the ground track keep inside every inclusion
// zone and outside every exclusion zone by the margin (plus an extra clearance)? Polygons are stored
// counter-clockwise. Exact tests (mission/plane_geometry.h), no sampling. Immutable after construction,
// thread-safe; shared read-only (std::shared_ptr<const>) by simulators on many threads.
#include <string>
#include <vector>

#include "mission/geofence.h"
#include "mission/plane_geometry.h"

namespace pdm {

class FenceGeometry {
 public:
  struct Zone {
    bool inclusion = false;
    bool circle = false;
    std::vector<Vec2> points;  // polygon, counter-clockwise
    Vec2 center;               // circle
    double radius_m = 0.0;
    std::string path;  // "/geofence/polygons/0" or "/geofence/circles/1"
  };

  explicit FenceGeometry(const Geofence& fence);

  [[nodiscard]] double margin() const { return margin_m_; }
  [[nodiscard]] const std::vector<Zone>& zones() const { return zones_; }
  [[nodiscard]] bool empty() const { return zones_.empty(); }

  // Whether the piece keeps the clearance margin + extra_m from every zone's boundary on the right side.
  [[nodiscard]] bool keeps(Vec2 p, double extra_m = 0.0) const { return breachedBy(p, extra_m) < 0; }
  [[nodiscard]] bool keeps(const Segment2& s, double extra_m = 0.0) const {
    return breachedBy(s, extra_m) < 0;
  }
  [[nodiscard]] bool keeps(const Arc2& a, double extra_m = 0.0) const { return breachedBy(a, extra_m) < 0; }
  // The index in zones() of the first zone the piece breaks, or -1.
  [[nodiscard]] int breachedBy(Vec2 p, double extra_m = 0.0) const;
  [[nodiscard]] int breachedBy(const Segment2& s, double extra_m = 0.0) const;
  [[nodiscard]] int breachedBy(const Arc2& a, double extra_m = 0.0) const;

 private:
  // The clearance asked for; a track that merely touches a boundary counts as crossing it.
  [[nodiscard]] double clearance(double extra_m) const;

  double margin_m_ = 0.0;
  std::vector<Zone> zones_;
};

}  // namespace pdm
