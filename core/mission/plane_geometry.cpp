// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/plane_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pdm {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

Vec2 sub(Vec2 p, Vec2 q) {
  return {p.x - q.x, p.y - q.y};
}
double dot(Vec2 p, Vec2 q) {
  return p.x * q.x + p.y * q.y;
}
double cross(Vec2 p, Vec2 q) {
  return p.x * q.y - p.y * q.x;
}
double wrapPositive(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}
int sign(double v) {
  return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0);
}

// q on the segment p-r, given that the three are collinear.
bool onSegment(Vec2 p, Vec2 q, Vec2 r) {
  return std::min(p.x, r.x) <= q.x && q.x <= std::max(p.x, r.x) && std::min(p.y, r.y) <= q.y &&
         q.y <= std::max(p.y, r.y);
}

}  // namespace

double distance(Vec2 p, Vec2 q) {
  return std::hypot(p.x - q.x, p.y - q.y);
}

double distancePointSegment(Vec2 p, const Segment2& s) {
  const Vec2 d = sub(s.b, s.a);
  const double len2 = dot(d, d);
  const double t = len2 > 0.0 ? std::clamp(dot(sub(p, s.a), d) / len2, 0.0, 1.0) : 0.0;
  return distance(p, {s.a.x + t * d.x, s.a.y + t * d.y});
}

bool segmentsMeet(const Segment2& s, const Segment2& t) {
  const int o1 = sign(cross(sub(s.b, s.a), sub(t.a, s.a)));
  const int o2 = sign(cross(sub(s.b, s.a), sub(t.b, s.a)));
  const int o3 = sign(cross(sub(t.b, t.a), sub(s.a, t.a)));
  const int o4 = sign(cross(sub(t.b, t.a), sub(s.b, t.a)));
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && onSegment(s.a, t.a, s.b)) || (o2 == 0 && onSegment(s.a, t.b, s.b)) ||
         (o3 == 0 && onSegment(t.a, s.a, t.b)) || (o4 == 0 && onSegment(t.a, s.b, t.b));
}

double distanceSegmentSegment(const Segment2& s, const Segment2& t) {
  if (segmentsMeet(s, t)) return 0.0;
  return std::min({distancePointSegment(s.a, t), distancePointSegment(s.b, t), distancePointSegment(t.a, s),
                   distancePointSegment(t.b, s)});
}

Vec2 arcPointAt(const Arc2& arc, double angle_rad) {
  return {arc.center.x + arc.radius_m * std::cos(angle_rad),
          arc.center.y + arc.radius_m * std::sin(angle_rad)};
}
Vec2 arcStart(const Arc2& arc) {
  return arcPointAt(arc, arc.start_rad);
}
Vec2 arcEnd(const Arc2& arc) {
  return arcPointAt(arc, arc.start_rad + arc.sweep_rad);
}

bool arcCovers(const Arc2& arc, double angle_rad) {
  if (std::abs(arc.sweep_rad) >= kTwoPi) return true;
  const double along = arc.sweep_rad >= 0.0 ? wrapPositive(angle_rad - arc.start_rad)
                                            : wrapPositive(arc.start_rad - angle_rad);
  return along <= std::abs(arc.sweep_rad);
}

double distancePointArc(Vec2 p, const Arc2& arc) {
  const Vec2 d = sub(p, arc.center);
  const double r = std::hypot(d.x, d.y);
  if (r == 0.0) return arc.radius_m;
  if (arcCovers(arc, std::atan2(d.y, d.x))) return std::abs(r - arc.radius_m);
  return std::min(distance(p, arcStart(arc)), distance(p, arcEnd(arc)));
}

double farthestOnArc(Vec2 p, const Arc2& arc) {
  const Vec2 d = sub(arc.center, p);
  const double r = std::hypot(d.x, d.y);
  if (r == 0.0) return arc.radius_m;
  if (arcCovers(arc, std::atan2(d.y, d.x))) return r + arc.radius_m;
  return std::max(distance(p, arcStart(arc)), distance(p, arcEnd(arc)));
}

bool arcMeetsSegment(const Arc2& arc, const Segment2& s) {
  // |a + t (b - a) - c|^2 = r^2 for t in [0, 1], at a direction the arc covers.
  const Vec2 d = sub(s.b, s.a), f = sub(s.a, arc.center);
  const double a = dot(d, d), b = 2.0 * dot(f, d), c = dot(f, f) - arc.radius_m * arc.radius_m;
  if (a == 0.0)
    return std::abs(std::sqrt(dot(f, f)) - arc.radius_m) < 1e-12 && arcCovers(arc, std::atan2(f.y, f.x));
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  for (double t : {(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)}) {
    if (t < 0.0 || t > 1.0) continue;
    const Vec2 q{f.x + t * d.x, f.y + t * d.y};
    if (arcCovers(arc, std::atan2(q.y, q.x))) return true;
  }
  return false;
}

double distanceArcSegment(const Arc2& arc, const Segment2& s) {
  if (arcMeetsSegment(arc, s)) return 0.0;
  // The least distance between the two curves is at an end point of one, or between interior points whose
  // joining line is normal to both: through the centre, perpendicular to the segment.
  double best = std::min({distancePointSegment(arcStart(arc), s), distancePointSegment(arcEnd(arc), s),
                          distancePointArc(s.a, arc), distancePointArc(s.b, arc)});
  const Vec2 d = sub(s.b, s.a);
  const double len = std::hypot(d.x, d.y);
  if (len > 0.0) {
    const Vec2 n{-d.y / len, d.x / len};
    for (double side : {1.0, -1.0}) {
      const double angle = std::atan2(side * n.y, side * n.x);
      if (!arcCovers(arc, angle)) continue;
      const Vec2 q = arcPointAt(arc, angle);
      const double t = dot(sub(q, s.a), d) / (len * len);
      if (t >= 0.0 && t <= 1.0) best = std::min(best, std::abs(cross(d, sub(q, s.a))) / len);
    }
  }
  return best;
}

bool pointInPolygon(Vec2 p, const std::vector<Vec2>& polygon) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

double signedDoubleArea(const std::vector<Vec2>& polygon) {
  double area = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) area += cross(polygon[i], polygon[(i + 1) % n]);
  return area;
}

bool polygonIsSimple(const std::vector<Vec2>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3 || signedDoubleArea(polygon) == 0.0) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Segment2 e{polygon[i], polygon[(i + 1) % n]};
    if (e.a.x == e.b.x && e.a.y == e.b.y) return false;  // a repeated vertex
    for (std::size_t j = i + 1; j < n; ++j) {
      const Segment2 f{polygon[j], polygon[(j + 1) % n]};
      const bool next = j == i + 1, wraps = i == 0 && j == n - 1;
      if (!next && !wraps) {
        if (segmentsMeet(e, f)) return false;
        continue;
      }
      // Neighbours share one vertex; they must not fold back onto each other.
      const Vec2 shared = next ? e.b : e.a;
      const Vec2 p = next ? e.a : e.b, q = next ? f.b : f.a;
      if (cross(sub(p, shared), sub(q, shared)) == 0.0 && dot(sub(p, shared), sub(q, shared)) > 0.0)
        return false;
    }
  }
  return true;
}

}  // namespace pdm
