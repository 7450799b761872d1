// SPDX-License-Identifier: GPL-3.0-or-later
// The kinematic vehicle's leg lengths (mission/point_distance.h) with TSPLIB's rounding: EUC_2D to the
// nearest integer (halves up), CEIL_2D up, ATT's pseudo-Euclidean rounding up, GEO on DDD.MM coordinates
// (TSPLIB's burma14, nodes 1 and 2: 153), and the table of a scenario (an explicit matrix as given).
#include "mission/point_distance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mission/scenario.h"

namespace pdm {
namespace {

Waypoint at(double x, double y, double z = 0.0) {
  Waypoint w;
  w.x_m = x;
  w.y_m = y;
  w.z_m = z;
  return w;
}

}  // namespace

TEST(PointDistance, EuclideanIsThreeDimensionalAndUnrounded) {
  EXPECT_DOUBLE_EQ(pointDistance(DistanceKind::Euclidean, at(0, 0, 0), at(1, 2, 2)), 3.0);
  EXPECT_NEAR(pointDistance(DistanceKind::Euclidean, at(0, 0), at(1, 1)), std::sqrt(2.0), 1e-15);
}

TEST(PointDistance, Euc2dRoundsToTheNearestIntegerHalvesUp) {
  EXPECT_EQ(pointDistance(DistanceKind::Euc2d, at(0, 0), at(3, 4.4)), 5.0);  // 5.325
  EXPECT_EQ(pointDistance(DistanceKind::Euc2d, at(0, 0), at(0, 2.5)), 3.0);  // a half goes up
  EXPECT_EQ(pointDistance(DistanceKind::Euc2d, at(0, 0), at(0, 2.49)), 2.0);
  EXPECT_EQ(pointDistance(DistanceKind::Euc2d, at(0, 0, 0), at(0, 0, 7)), 0.0) << "2-D: z is ignored";
}

TEST(PointDistance, Ceil2dRoundsUp) {
  EXPECT_EQ(pointDistance(DistanceKind::Ceil2d, at(0, 0), at(3, 4.1)), 6.0);
  EXPECT_EQ(pointDistance(DistanceKind::Ceil2d, at(0, 0), at(3, 4)), 5.0);
}

TEST(PointDistance, AttRoundsThePseudoEuclideanLengthUp) {
  EXPECT_EQ(pointDistance(DistanceKind::Att, at(0, 0), at(10, 30)), 10.0);  // r = 10 exactly
  EXPECT_EQ(pointDistance(DistanceKind::Att, at(0, 0), at(10, 31)), 11.0);  // r = 10.30: nint 10 < r
  EXPECT_EQ(pointDistance(DistanceKind::Att, at(6734, 1453), at(2233, 10)), 1495.0);  // att48 1-2: r = 1494.7
}

TEST(PointDistance, GeoIsTsplibsGreatCircleOnDegreesAndMinutes) {
  EXPECT_EQ(pointDistance(DistanceKind::Geo, at(0, 0), at(0, 1.0)), 112.0);   // one degree of longitude
  EXPECT_EQ(pointDistance(DistanceKind::Geo, at(0, 0), at(0, 1.30)), 167.0);  // 1 deg 30 min
  EXPECT_EQ(pointDistance(DistanceKind::Geo, at(16.47, 96.10), at(16.47, 94.44)), 153.0);  // burma14 d(1,2)
  EXPECT_EQ(pointDistance(DistanceKind::Geo, at(16.47, 96.10), at(16.47, 96.10)), 1.0)
      << "TSPLIB's +1 before truncation gives coincident points 1";
}

TEST(PointDistance, TableOfAScenarioUsesItsDistanceOrItsMatrix) {
  Scenario s;
  s.waypoints = {at(0, 0), at(3, 4.4), at(0, 2.5)};
  for (int i = 0; i < 3; ++i) s.waypoints[static_cast<std::size_t>(i)].id = i + 1;
  KinematicSettings k;
  k.distance = DistanceKind::Euc2d;
  s.kinematic = k;
  const std::vector<double> t = legLengthTable(s);
  ASSERT_EQ(t.size(), 9u);
  EXPECT_EQ(t[0 * 3 + 1], 5.0);
  EXPECT_EQ(t[0 * 3 + 2], 3.0);
  EXPECT_EQ(t[1 * 3 + 1], 0.0);

  s.kinematic->distance = DistanceKind::Matrix;
  s.kinematic->matrix = {9, 1, 2, 3, 9, 4, 5, 6, 9};  // asymmetric, with a diagonal that must not count
  const std::vector<double> m = legLengthTable(s);
  EXPECT_EQ(m, (std::vector<double>{0, 1, 2, 3, 0, 4, 5, 6, 0}));
  s.kinematic->matrix.pop_back();
  EXPECT_THROW((void)legLengthTable(s), std::invalid_argument);
}

}  // namespace pdm
