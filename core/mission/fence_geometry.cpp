// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/fence_geometry.h"

#include <algorithm>
#include <limits>

namespace pdm {
namespace {

constexpr double kTouch_m = 1e-6;

// The least distance from a piece to the edges of a polygon.
template <class Piece, class EdgeDistance>
double edgeDistance(const Piece& piece, const std::vector<Vec2>& polygon, EdgeDistance dist) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i)
    best = std::min(best, dist(piece, Segment2{polygon[i], polygon[(i + 1) % n]}));
  return best;
}

}  // namespace

FenceGeometry::FenceGeometry(const Geofence& fence) : margin_m_(fence.margin_m) {
  for (std::size_t i = 0; i < fence.polygons.size(); ++i) {
    Zone z;
    z.inclusion = fence.polygons[i].inclusion;
    for (const FencePoint& p : fence.polygons[i].points) z.points.push_back({p.x_m, p.y_m});
    if (signedDoubleArea(z.points) < 0.0) std::reverse(z.points.begin(), z.points.end());
    z.path = "/geofence/polygons/" + std::to_string(i);
    zones_.push_back(std::move(z));
  }
  for (std::size_t i = 0; i < fence.circles.size(); ++i) {
    const FenceCircle& c = fence.circles[i];
    Zone z;
    z.inclusion = c.inclusion;
    z.circle = true;
    z.center = {c.x_m, c.y_m};
    z.radius_m = c.radius_m;
    z.path = "/geofence/circles/" + std::to_string(i);
    zones_.push_back(std::move(z));
  }
}

double FenceGeometry::clearance(double extra_m) const {
  return std::max(kTouch_m, margin_m_ + extra_m);
}

int FenceGeometry::breachedBy(Vec2 p, double extra_m) const {
  const double c = clearance(extra_m);
  for (std::size_t k = 0; k < zones_.size(); ++k) {
    const Zone& z = zones_[k];
    bool ok = true;
    if (z.circle) {
      const double d = distance(p, z.center);
      ok = z.inclusion ? d <= z.radius_m - c : d >= z.radius_m + c;
    } else {
      const bool inside = pointInPolygon(p, z.points);
      ok = inside == z.inclusion && edgeDistance(p, z.points, [](Vec2 q, const Segment2& e) {
                                      return distancePointSegment(q, e);
                                    }) >= c;
    }
    if (!ok) return static_cast<int>(k);
  }
  return -1;
}

int FenceGeometry::breachedBy(const Segment2& s, double extra_m) const {
  const double c = clearance(extra_m);
  for (std::size_t k = 0; k < zones_.size(); ++k) {
    const Zone& z = zones_[k];
    bool ok = true;
    if (z.circle) {
      ok = z.inclusion ? std::max(distance(s.a, z.center), distance(s.b, z.center)) <= z.radius_m - c
                       : distancePointSegment(z.center, s) >= z.radius_m + c;
    } else {
      // Clear of every edge and one end on the right side: the whole segment is (it cannot cross an edge).
      ok = pointInPolygon(s.a, z.points) == z.inclusion &&
           edgeDistance(s, z.points, [](const Segment2& a, const Segment2& e) {
             return distanceSegmentSegment(a, e);
           }) >= c;
    }
    if (!ok) return static_cast<int>(k);
  }
  return -1;
}

int FenceGeometry::breachedBy(const Arc2& a, double extra_m) const {
  const double c = clearance(extra_m);
  for (std::size_t k = 0; k < zones_.size(); ++k) {
    const Zone& z = zones_[k];
    bool ok = true;
    if (z.circle) {
      ok = z.inclusion ? farthestOnArc(z.center, a) <= z.radius_m - c
                       : distancePointArc(z.center, a) >= z.radius_m + c;
    } else {
      ok = pointInPolygon(arcStart(a), z.points) == z.inclusion &&
           edgeDistance(a, z.points,
                        [](const Arc2& arc, const Segment2& e) { return distanceArcSegment(arc, e); }) >= c;
    }
    if (!ok) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace pdm
