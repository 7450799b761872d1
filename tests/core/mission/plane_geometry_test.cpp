// SPDX-License-Identifier: GPL-3.0-or-later
// The exact distances of plane_geometry.h against brute force: dense samples of both pieces.
#include "mission/plane_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace pdm {
namespace {

// Samples of a piece; the true distance lies within the sampling step of the sampled one.
std::vector<Vec2> samples(const Segment2& s, int n = 2000) {
  std::vector<Vec2> out;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    out.push_back({s.a.x + t * (s.b.x - s.a.x), s.a.y + t * (s.b.y - s.a.y)});
  }
  return out;
}
std::vector<Vec2> samples(const Arc2& a, int n = 2000) {
  std::vector<Vec2> out;
  for (int i = 0; i <= n; ++i) out.push_back(arcPointAt(a, a.start_rad + a.sweep_rad * i / n));
  return out;
}
double sampledDistance(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  double best = std::numeric_limits<double>::infinity();
  for (Vec2 a : p)
    for (Vec2 b : q) best = std::min(best, distance(a, b));
  return best;
}

TEST(PlaneGeometry, PointAndSegmentDistances) {
  const Segment2 s{{0, 0}, {10, 0}};
  EXPECT_DOUBLE_EQ(distancePointSegment({5, 3}, s), 3.0);
  EXPECT_DOUBLE_EQ(distancePointSegment({-3, 4}, s), 5.0);
  EXPECT_TRUE(segmentsMeet(s, {{5, -1}, {5, 1}}));
  EXPECT_TRUE(segmentsMeet(s, {{10, 0}, {12, 5}}));  // touching at an end
  EXPECT_FALSE(segmentsMeet(s, {{11, -1}, {11, 1}}));
  EXPECT_TRUE(segmentsMeet(s, {{2, 0}, {4, 0}}));  // collinear overlap
  EXPECT_DOUBLE_EQ(distanceSegmentSegment(s, {{11, -1}, {11, 1}}), 1.0);
}

TEST(PlaneGeometry, ArcCoversOnlyItsSweepInItsDirection) {
  const Arc2 left{{0, 0}, 10, 0.0, std::numbers::pi / 2};
  EXPECT_TRUE(arcCovers(left, std::numbers::pi / 4));
  EXPECT_FALSE(arcCovers(left, -std::numbers::pi / 4));
  const Arc2 right{{0, 0}, 10, 0.0, -std::numbers::pi / 2};
  EXPECT_TRUE(arcCovers(right, -std::numbers::pi / 4));
  EXPECT_FALSE(arcCovers(right, std::numbers::pi / 4));
  EXPECT_TRUE(arcCovers({{0, 0}, 10, 1.0, 2 * std::numbers::pi}, 3.0));
  EXPECT_NEAR(arcEnd(left).x, 0.0, 1e-12);
  EXPECT_NEAR(arcEnd(left).y, 10.0, 1e-12);
}

TEST(PlaneGeometry, ArcDistancesMatchDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-30.0, 30.0), angle(-std::numbers::pi, std::numbers::pi),
      sweep(-2 * std::numbers::pi, 2 * std::numbers::pi);
  for (int trial = 0; trial < 300; ++trial) {
    const Arc2 arc{{u(rng), u(rng)}, 2.0 + std::abs(u(rng)) / 2, angle(rng), sweep(rng)};
    const Segment2 s{{u(rng), u(rng)}, {u(rng), u(rng)}};
    const Vec2 p{u(rng), u(rng)};
    // Sampling steps: the arc's at most r |sweep| / 2000, the segment's its length / 2000.
    const double tol = 0.05;
    const auto arc_points = samples(arc), seg_points = samples(s);
    EXPECT_NEAR(distanceArcSegment(arc, s), sampledDistance(arc_points, seg_points), tol) << trial;
    EXPECT_NEAR(distancePointArc(p, arc), sampledDistance({p}, arc_points), tol) << trial;
    double far = 0.0;
    for (Vec2 q : arc_points) far = std::max(far, distance(p, q));
    EXPECT_NEAR(farthestOnArc(p, arc), far, tol) << trial;
    EXPECT_GE(distanceArcSegment(arc, s), 0.0);
  }
}

TEST(PlaneGeometry, ArcMeetsASegmentOnlyWithinItsSweep) {
  const Arc2 upper{{0, 0}, 10, 0.0, std::numbers::pi};  // y >= 0 half
  EXPECT_TRUE(arcMeetsSegment(upper, {{-20, 5}, {20, 5}}));
  EXPECT_FALSE(arcMeetsSegment(upper, {{-20, -5}, {20, -5}}));
  EXPECT_NEAR(distanceArcSegment(upper, {{-20, -5}, {20, -5}}), 5.0, 1e-12);  // at the arc's ends (+-10, 0)
  EXPECT_NEAR(distanceArcSegment(upper, {{-5, 12}, {5, 12}}), 2.0, 1e-12);    // over the top
}

TEST(PlaneGeometry, PolygonsInsideAndSimple) {
  const std::vector<Vec2> square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_TRUE(pointInPolygon({5, 5}, square));
  EXPECT_FALSE(pointInPolygon({15, 5}, square));
  EXPECT_GT(signedDoubleArea(square), 0.0);
  EXPECT_TRUE(polygonIsSimple(square));
  EXPECT_FALSE(polygonIsSimple({{0, 0}, {10, 10}, {10, 0}, {0, 10}}));         // a bow tie
  EXPECT_FALSE(polygonIsSimple({{0, 0}, {10, 0}, {20, 0}}));                   // no area
  EXPECT_FALSE(polygonIsSimple({{0, 0}, {10, 0}, {10, 0}, {0, 10}}));          // repeated vertex
  EXPECT_TRUE(polygonIsSimple({{0, 0}, {10, 0}, {10, 10}, {5, 2}, {0, 10}}));  // concave
}

}  // namespace
}  // namespace pdm
