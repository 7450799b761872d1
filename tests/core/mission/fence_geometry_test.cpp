// SPDX-License-Identifier: GPL-3.0-or-later
// Inclusion and exclusion zones with a margin, for points, segments and arcs (turns and helix circles).
#include "mission/fence_geometry.h"

#include <gtest/gtest.h>

#include <numbers>

namespace pdm {
namespace {

Geofence squareNoFly(double margin) {
  Geofence f;
  f.margin_m = margin;
  // clockwise on purpose: stored counter-clockwise
  f.polygons.push_back({false, {{100, 100}, {100, 200}, {200, 200}, {200, 100}}});
  return f;
}

TEST(FenceGeometry, ExclusionPolygonKeepsTheMarginForPointsSegmentsAndArcs) {
  const FenceGeometry g(squareNoFly(20));
  EXPECT_TRUE(g.keeps(Vec2{0, 0}));
  EXPECT_FALSE(g.keeps(Vec2{150, 150}));
  EXPECT_FALSE(g.keeps(Vec2{150, 85}));  // outside, within the margin
  EXPECT_TRUE(g.keeps(Vec2{150, 79}));
  EXPECT_TRUE(g.keeps(Segment2{{0, 75}, {300, 75}}));
  EXPECT_FALSE(g.keeps(Segment2{{0, 85}, {300, 85}}));
  EXPECT_FALSE(g.keeps(Segment2{{0, 150}, {300, 150}}));  // straight through
  EXPECT_FALSE(g.keeps(Segment2{{0, 0}, {300, 300}}));    // corner to corner
  EXPECT_TRUE(g.keeps(Segment2{{0, 0}, {50, 50}}, 5.0));
  EXPECT_FALSE(g.keeps(Segment2{{0, 0}, {90, 90}}, 5.0));  // the extra clearance counts
  // A full circle (a helix seen from above) of radius 50 centred 60 m below the zone's edge: it reaches
  // 10 m from it.
  EXPECT_FALSE(g.keeps(Arc2{{150, 40}, 50, 0.0, 2 * std::numbers::pi}));
  // Only the lower half of it: 60 m away at its closest.
  EXPECT_TRUE(g.keeps(Arc2{{150, 40}, 50, std::numbers::pi, std::numbers::pi}));
  EXPECT_EQ(g.breachedBy(Vec2{150, 150}), 0);
  EXPECT_EQ(g.zones()[0].path, "/geofence/polygons/0");
}

TEST(FenceGeometry, InclusionZonesKeepTheTrackInside) {
  Geofence f;
  f.margin_m = 10;
  f.polygons.push_back({true, {{-500, -500}, {500, -500}, {500, 500}, {-500, 500}}});
  f.circles.push_back({true, 0, 0, 600});
  const FenceGeometry g(f);
  EXPECT_TRUE(g.keeps(Segment2{{-400, -400}, {400, 400}}));
  EXPECT_FALSE(g.keeps(Segment2{{0, 0}, {495, 0}}));  // within the margin of the square's edge
  EXPECT_FALSE(g.keeps(Segment2{{0, 0}, {700, 0}}));
  EXPECT_TRUE(g.keeps(Arc2{{0, 0}, 400, 0.0, 2 * std::numbers::pi}));
  EXPECT_FALSE(g.keeps(Arc2{{0, 0}, 495, 0.0, 0.1}));  // outside the square's margin near (495, 25)
  EXPECT_EQ(g.breachedBy(Vec2{550, 0}), 0);
}

TEST(FenceGeometry, ExclusionCircle) {
  Geofence f;
  f.circles.push_back({false, 0, 0, 100});
  const FenceGeometry g(f);
  EXPECT_FALSE(g.keeps(Segment2{{-200, 50}, {200, 50}}));
  EXPECT_TRUE(g.keeps(Segment2{{-200, 101}, {200, 101}}));
  EXPECT_FALSE(g.keeps(Segment2{{-200, 100}, {200, 100}}));  // touching counts as crossing
  EXPECT_TRUE(g.keeps(Arc2{{0, 0}, 150, 0.0, std::numbers::pi}));
  EXPECT_EQ(g.zones()[0].path, "/geofence/circles/0");
}

}  // namespace
}  // namespace pdm
