// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/fence_geometry.h"

#include <algorithm>
#include <limits>

namespace pdm {
namespace {

constexpr double kTouch_m = 1e-6;

// Axis-aligned bounding boxes: a piece whose box lies more than c from an edge's box lies more than c from
// the edge, so most edges are passed over without the exact distance (the answer is the same).
struct Box {
  double x0, y0, x1, y1;
};
Box box(Vec2 p) {
  return {p.x, p.y, p.x, p.y};
}
Box box(const Segment2& s) {
  return {std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y), std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y)};
}
Box box(const Arc2& a) {  // the whole circle's: enough for a bound
  return {a.center.x - a.radius_m, a.center.y - a.radius_m, a.center.x + a.radius_m, a.center.y + a.radius_m};
}
bool apart(const Box& a, const Box& b, double c) {
  return a.x0 > b.x1 + c || b.x0 > a.x1 + c || a.y0 > b.y1 + c || b.y0 > a.y1 + c;
}

// Whether a piece keeps at least c from every edge of a polygon.
template <class Piece, class EdgeDistance>
bool clearOfEdges(const Piece& piece, const std::vector<Vec2>& polygon, double c, EdgeDistance dist) {
  const Box p = box(piece);
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Segment2 e{polygon[i], polygon[(i + 1) % n]};
    if (apart(p, box(e), c)) continue;
    if (dist(piece, e) < c) return false;
  }
  return true;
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
      ok = inside == z.inclusion &&
           clearOfEdges(p, z.points, c, [](Vec2 q, const Segment2& e) { return distancePointSegment(q, e); });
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
           clearOfEdges(s, z.points, c,
                        [](const Segment2& a, const Segment2& e) { return distanceSegmentSegment(a, e); });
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
           clearOfEdges(a, z.points, c,
                        [](const Arc2& arc, const Segment2& e) { return distanceArcSegment(arc, e); });
    }
    if (!ok) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace pdm
