// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Exact planar geometry of the pieces a predicted ground track is made of (docs/simulator.md#forces-power-and-current): straight
// segments and circular arcs (turns; a helix seen from above is a full circle), against points, segments and
// polygons. Metres in the local frame (x east, y north); angles in radians from east, counter-clockwise.
// Pure functions on value types, thread-safe.
#include <vector>

namespace pdm {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

struct Segment2 {
  Vec2 a, b;
};

// The arc of the circle (center, radius) from angle start_rad over sweep_rad (> 0 counter-clockwise, < 0
// clockwise; |sweep| >= 2 pi is the whole circle).
struct Arc2 {
  Vec2 center;
  double radius_m = 0.0;
  double start_rad = 0.0;
  double sweep_rad = 0.0;
};

[[nodiscard]] double distance(Vec2 p, Vec2 q);
[[nodiscard]] double distancePointSegment(Vec2 p, const Segment2& s);
// Whether the two closed segments share a point.
[[nodiscard]] bool segmentsMeet(const Segment2& s, const Segment2& t);
[[nodiscard]] double distanceSegmentSegment(const Segment2& s, const Segment2& t);

[[nodiscard]] Vec2 arcPointAt(const Arc2& arc, double angle_rad);
[[nodiscard]] Vec2 arcStart(const Arc2& arc);
[[nodiscard]] Vec2 arcEnd(const Arc2& arc);
// Whether the direction `angle_rad` from the centre lies on the arc.
[[nodiscard]] bool arcCovers(const Arc2& arc, double angle_rad);
[[nodiscard]] double distancePointArc(Vec2 p, const Arc2& arc);
// The largest distance from p to a point of the arc.
[[nodiscard]] double farthestOnArc(Vec2 p, const Arc2& arc);
[[nodiscard]] bool arcMeetsSegment(const Arc2& arc, const Segment2& s);
[[nodiscard]] double distanceArcSegment(const Arc2& arc, const Segment2& s);

// Even-odd rule; a point on the boundary may count either way (callers keep a clearance from it).
[[nodiscard]] bool pointInPolygon(Vec2 p, const std::vector<Vec2>& polygon);
// Twice the signed area (> 0: counter-clockwise).
[[nodiscard]] double signedDoubleArea(const std::vector<Vec2>& polygon);
// No two edges meet except neighbours at their shared vertex, and the area is not zero.
[[nodiscard]] bool polygonIsSimple(const std::vector<Vec2>& polygon);

}  // namespace pdm
