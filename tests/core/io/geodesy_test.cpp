// SPDX-License-Identifier: GPL-3.0-or-later
// LocalFrame: round trips, known offsets against the WGS84 radii of curvature, and the "flat" heights of
// docs/formats.md#route-files-in-the-station-file-menu.
#include "io/geodesy.h"
#include "support/test_units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pdm {
namespace {

constexpr double kA = 6378137.0;            // WGS84 semi-major axis
constexpr double kF = 1.0 / 298.257223563;  // WGS84 flattening
constexpr double kE2 = kF * (2.0 - kF);
using test::kDeg;

const GeoHome kHome{37.0860, -76.3810, 3.0};

double meridianRadius(double lat_deg) {
  const double s = std::sin(lat_deg * kDeg);
  return kA * (1.0 - kE2) / std::pow(1.0 - kE2 * s * s, 1.5);
}
double primeVerticalRadius(double lat_deg) {
  const double s = std::sin(lat_deg * kDeg);
  return kA / std::sqrt(1.0 - kE2 * s * s);
}

TEST(Geodesy, HomeIsTheOrigin) {
  const LocalFrame frame(kHome);
  const GeodeticPoint g = frame.toGeodetic(0, 0, 0);
  EXPECT_DOUBLE_EQ(g.lat_deg, kHome.lat_deg);
  EXPECT_DOUBLE_EQ(g.lon_deg, kHome.lon_deg);
  EXPECT_DOUBLE_EQ(g.alt_amsl_m, kHome.alt_amsl_m);
  const LocalPoint p = frame.toLocal(kHome.lat_deg, kHome.lon_deg, kHome.alt_amsl_m);
  EXPECT_NEAR(p.x_m, 0.0, 1e-9);
  EXPECT_NEAR(p.y_m, 0.0, 1e-9);
  EXPECT_NEAR(p.z_m, 0.0, 1e-9);
}

TEST(Geodesy, ThousandMetresNorthIsAboutNineThousandthsOfADegree) {
  const LocalFrame frame(kHome);
  const GeodeticPoint g = frame.toGeodetic(0, 1000, 0);
  const double expected = 1000.0 / meridianRadius(kHome.lat_deg) / kDeg;  // 0.00901 deg
  EXPECT_NEAR(g.lat_deg - kHome.lat_deg, 0.009, 1e-4);
  EXPECT_NEAR(g.lat_deg - kHome.lat_deg, expected, 1e-7);
  EXPECT_NEAR(g.lon_deg, kHome.lon_deg, 1e-9);
}

TEST(Geodesy, ThousandMetresEastFollowsTheParallelRadius) {
  const LocalFrame frame(kHome);
  const GeodeticPoint g = frame.toGeodetic(1000, 0, 0);
  const double expected =
      1000.0 / (primeVerticalRadius(kHome.lat_deg) * std::cos(kHome.lat_deg * kDeg)) / kDeg;
  EXPECT_NEAR(g.lon_deg - kHome.lon_deg, expected, 1e-7);  // 0.01125 deg at 37 N
  EXPECT_GT(g.lon_deg, kHome.lon_deg);                     // east is +x
  EXPECT_NEAR(g.lat_deg, kHome.lat_deg, 1e-6);
}

TEST(Geodesy, AltitudeIsHomePlusZNotTheCurvedHeight) {
  const LocalFrame frame(kHome);
  // 20 km out the tangent plane is 31 m above the ellipsoid; Reverse's height would say so, the file must
  // not.
  const GeodeticPoint g = frame.toGeodetic(20000, 0, 120);
  EXPECT_DOUBLE_EQ(g.alt_amsl_m, kHome.alt_amsl_m + 120);
  EXPECT_DOUBLE_EQ(frame.toLocal(g.lat_deg, g.lon_deg, g.alt_amsl_m).z_m, 120);
}

TEST(Geodesy, RoundTripWithinAMillimetreAtTwentyKilometres) {
  const LocalFrame frame(kHome);
  for (double angle_deg = 0; angle_deg < 360; angle_deg += 30) {
    for (double z : {-300.0, 0.0, 450.0, 5000.0}) {
      const double x = 20000 * std::cos(angle_deg * kDeg), y = 20000 * std::sin(angle_deg * kDeg);
      const GeodeticPoint g = frame.toGeodetic(x, y, z);
      const LocalPoint p = frame.toLocal(g.lat_deg, g.lon_deg, g.alt_amsl_m);
      EXPECT_NEAR(p.x_m, x, 1e-3) << angle_deg << " deg, z " << z;
      EXPECT_NEAR(p.y_m, y, 1e-3) << angle_deg << " deg, z " << z;
      EXPECT_NEAR(p.z_m, z, 1e-3) << angle_deg << " deg, z " << z;
    }
  }
}

TEST(Geodesy, RoundTripAcrossTheAntimeridianAndInTheSouth) {
  const LocalFrame frame({-45.5, 179.95, 100.0});
  const GeodeticPoint g = frame.toGeodetic(20000, -15000, 700);
  EXPECT_LT(g.lon_deg, -179.0);  // crossed 180 E
  EXPECT_LT(g.lat_deg, -45.5);   // south of home
  const LocalPoint p = frame.toLocal(g.lat_deg, g.lon_deg, g.alt_amsl_m);
  EXPECT_NEAR(p.x_m, 20000, 1e-3);
  EXPECT_NEAR(p.y_m, -15000, 1e-3);
  EXPECT_NEAR(p.z_m, 700, 1e-3);
}

TEST(Geodesy, RoundTripFarFromHome) {
  // The scenario limit is 1000 km; the height search still converges there.
  const LocalFrame frame(kHome);
  const GeodeticPoint g = frame.toGeodetic(-900000, 600000, 2000);
  const LocalPoint p = frame.toLocal(g.lat_deg, g.lon_deg, g.alt_amsl_m);
  EXPECT_NEAR(p.x_m, -900000, 1e-3);
  EXPECT_NEAR(p.y_m, 600000, 1e-3);
  EXPECT_NEAR(p.z_m, 2000, 1e-3);
}

}  // namespace
}  // namespace pdm
