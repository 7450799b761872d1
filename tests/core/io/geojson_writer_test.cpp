// SPDX-License-Identifier: GPL-3.0-or-later
// The GeoJSON writer (RFC 7946): positions [lon, lat] with no third coordinate, altitudes AMSL and relative
// to home in properties, a LineString for the route and a Point per waypoint.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/geodesy.h"
#include "io/route_export.h"
#include "route_export_test_support.h"

namespace pdm {
namespace {

using nlohmann::json;
using test::exportOf;

TEST(GeoJsonWriter, IsAFeatureCollectionOfALineAndAPointPerWaypoint) {
  const json j = json::parse(writeGeoJson(exportOf(RouteFormat::GeoJson)));
  EXPECT_EQ(j["type"], "FeatureCollection");
  ASSERT_EQ(j["features"].size(), 5u);
  EXPECT_EQ(j["features"][0]["geometry"]["type"], "LineString");
  for (std::size_t i = 1; i < 5; ++i) {
    EXPECT_EQ(j["features"][i]["type"], "Feature");
    EXPECT_EQ(j["features"][i]["geometry"]["type"], "Point");
  }
}

TEST(GeoJsonWriter, PositionsAreLonLatWithoutAltitude) {
  const RouteExport e = exportOf(RouteFormat::GeoJson);
  const json j = json::parse(writeGeoJson(e));
  const LocalFrame frame(e.scenario.home);
  const json line = j["features"][0]["geometry"]["coordinates"];
  ASSERT_EQ(line.size(), e.route.size());
  for (std::size_t i = 0; i < line.size(); ++i) {
    const Waypoint& w = *e.scenario.findWaypoint(e.route[i]);
    const GeodeticPoint g = frame.toGeodetic(w.x_m, w.y_m, w.z_m);
    ASSERT_EQ(line[i].size(), 2u) << "a third coordinate would mean height above the ellipsoid";
    EXPECT_DOUBLE_EQ(line[i][0].get<double>(), g.lon_deg) << "longitude first";
    EXPECT_DOUBLE_EQ(line[i][1].get<double>(), g.lat_deg);
  }
  const json point = j["features"][1];
  EXPECT_EQ(point["properties"]["id"], 3);
  ASSERT_EQ(point["geometry"]["coordinates"].size(), 2u);
  EXPECT_LT(point["geometry"]["coordinates"][0].get<double>(), -76.0);  // lon of the test area
  EXPECT_GT(point["geometry"]["coordinates"][1].get<double>(), 37.0);   // lat
}

TEST(GeoJsonWriter, AltitudesAreInProperties) {
  const RouteExport e = exportOf(RouteFormat::GeoJson);
  const json j = json::parse(writeGeoJson(e));
  const json props = j["features"][0]["properties"];
  ASSERT_EQ(props["alt_amsl_m"].size(), e.route.size());
  ASSERT_EQ(props["alt_rel_m"].size(), e.route.size());
  EXPECT_DOUBLE_EQ(props["alt_rel_m"][0].get<double>(), 850.0);   // waypoint 3
  EXPECT_DOUBLE_EQ(props["alt_amsl_m"][0].get<double>(), 853.0);  // home 3 m AMSL + 850
  EXPECT_EQ(props["route"], json::parse("[3, 1234, 2, 1]"));
  const json p1234 = j["features"][2]["properties"];
  EXPECT_EQ(p1234["id"], 1234);
  EXPECT_DOUBLE_EQ(p1234["alt_rel_m"].get<double>(), 1234.5);
  EXPECT_DOUBLE_EQ(p1234["alt_amsl_m"].get<double>(), 1237.5);
  EXPECT_DOUBLE_EQ(p1234["reward"].get<double>(), 95);
}

TEST(GeoJsonWriter, PredictionsAppearWhenGivenAndNullWhenNotReached) {
  RouteExport e = exportOf(RouteFormat::GeoJson);
  e.arrivals = test::sampleArrivals();
  const json j = json::parse(writeGeoJson(e));
  EXPECT_DOUBLE_EQ(j["features"][1]["properties"]["arrival_t_s"].get<double>(), 812.5);
  EXPECT_TRUE(j["features"][3]["properties"]["soc"].is_null());
}

}  // namespace
}  // namespace pdm
