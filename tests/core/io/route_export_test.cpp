// SPDX-License-Identifier: GPL-3.0-or-later
// Route export as a whole: format from name and extension, the checks before writing, saving, and every
// writer under a comma-decimal locale (de_DE.UTF-8).
#include "io/route_export.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "route_export_test_support.h"

namespace pdm {
namespace {

using test::exportOf;

TEST(RouteExport, FormatFromExtensionIgnoresCase) {
  EXPECT_EQ(formatFromPath("a/b/mission.plan"), RouteFormat::QgcPlan);
  EXPECT_EQ(formatFromPath("mission.WAYPOINTS"), RouteFormat::Waypoints);
  EXPECT_EQ(formatFromPath("route.kml"), RouteFormat::Kml);
  EXPECT_EQ(formatFromPath("route.geojson"), RouteFormat::GeoJson);
  EXPECT_EQ(formatFromPath("route.json"), RouteFormat::GeoJson);
  EXPECT_EQ(formatFromPath("route.Csv"), RouteFormat::Csv);
  EXPECT_EQ(formatFromPath("route.txt"), std::nullopt);
  EXPECT_EQ(formatFromPath("route"), std::nullopt);
  EXPECT_EQ(formatFromPath("plan"), std::nullopt);
}

TEST(RouteExport, FormatNamesRoundTrip) {
  for (RouteFormat f : {RouteFormat::QgcPlan, RouteFormat::Waypoints, RouteFormat::Kml, RouteFormat::GeoJson,
                        RouteFormat::Csv})
    EXPECT_EQ(routeFormatFromName(routeFormatName(f)), f);
  EXPECT_EQ(routeFormatFromName("PLAN"), RouteFormat::QgcPlan);
  EXPECT_EQ(routeFormatFromName("xml"), std::nullopt);
}

TEST(RouteExport, ProblemsAreFoundBeforeWriting) {
  RouteExport e = exportOf(RouteFormat::QgcPlan);
  EXPECT_EQ(routeExportProblem(e), std::nullopt);
  e.route = {};
  EXPECT_NE(routeExportProblem(e), std::nullopt);
  e.route = {3, 2};
  EXPECT_NE(routeExportProblem(e)->find("end at home"), std::string::npos);
  e.route = {3, 77, 1};
  EXPECT_NE(routeExportProblem(e)->find("77"), std::string::npos);
  e.route = {3, 1};
  e.arrivals = test::sampleArrivals();  // 4 entries for a route of 2
  EXPECT_NE(routeExportProblem(e)->find("arrivals"), std::string::npos);
}

TEST(RouteExport, SaveWritesTheWriterTextAndReportsAnUnwritableDirectory) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("pdm_route_export_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const RouteExport e = exportOf(RouteFormat::Waypoints);
  std::string error;
  ASSERT_TRUE(saveRouteFile(e, dir / "r.waypoints", &error)) << error;
  std::ifstream in(dir / "r.waypoints", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), writeWaypointsFile(e));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1) << "no temporary file left";

  EXPECT_FALSE(saveRouteFile(e, dir / "missing" / "r.waypoints", &error));
  EXPECT_NE(error.find("cannot create"), std::string::npos) << error;
  RouteExport bad = e;
  bad.route = {2};
  EXPECT_FALSE(saveRouteFile(bad, dir / "bad.waypoints", &error));
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.waypoints"));
  std::filesystem::remove_all(dir);
}

// The locale that breaks naive writers: ',' as the decimal point and '.' grouping thousands.
TEST(RouteExport, EveryFormatUsesADecimalPointUnderAGermanLocale) {
  std::string plan, waypoints, kml, geojson, csv;
  {
    test::CommaLocale german;
    ASSERT_TRUE(german.active());
    std::ostringstream probe;
    probe << 1234.5;
    ASSERT_EQ(probe.str(), "1.234,5")
        << "the locale is not a comma-decimal one; the test would prove nothing";
    RouteExport e = exportOf(RouteFormat::QgcPlan);
    e.arrivals = test::sampleArrivals();
    plan = writeQgcPlan(e);
    waypoints = writeWaypointsFile(e);
    kml = writeKml(e);
    geojson = writeGeoJson(e);
    csv = writeRouteCsv(e);
  }
  // .waypoints: no ',' at all, and the home row as in the C locale.
  EXPECT_EQ(waypoints.find(','), std::string::npos) << waypoints;
  EXPECT_NE(waypoints.find("\t37.08600000\t-76.38100000\t3.000000\t"), std::string::npos) << waypoints;
  // CSV: exactly 12 commas a row (13 fields), and numbers written with '.'.
  const auto rows = test::splitLines(csv);
  for (std::size_t i = 2; i < rows.size(); ++i)  // row 1 has a quoted name with a comma in it
    EXPECT_EQ(std::count(rows[i].begin(), rows[i].end(), ','), 12) << rows[i];
  EXPECT_NE(csv.find("1234,,12345.5,-4321.25,1234.5,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",812.5,0.75,61.25"), std::string::npos) << csv;
  // KML: tuples still "lon,lat,alt" with '.' decimals.
  EXPECT_NE(kml.find("-76.38100000,37.08600000,3.000"), std::string::npos) << kml;
  EXPECT_NE(kml.find("<value>46.5</value>"), std::string::npos);
  // JSON formats parse to the same numbers.
  const auto j = nlohmann::json::parse(plan);
  EXPECT_DOUBLE_EQ(j["mission"]["plannedHomePosition"][0].get<double>(), 37.086);
  EXPECT_DOUBLE_EQ(j["mission"]["items"][3]["Altitude"].get<double>(), 1234.5);  // after 2 speeds, 1 waypoint
  const auto g = nlohmann::json::parse(geojson);
  EXPECT_DOUBLE_EQ(g["features"][2]["properties"]["alt_rel_m"].get<double>(), 1234.5);
  // And the texts equal those written in the C locale.
  RouteExport e = exportOf(RouteFormat::QgcPlan);
  e.arrivals = test::sampleArrivals();
  EXPECT_EQ(plan, writeQgcPlan(e));
  EXPECT_EQ(waypoints, writeWaypointsFile(e));
  EXPECT_EQ(kml, writeKml(e));
  EXPECT_EQ(geojson, writeGeoJson(e));
  EXPECT_EQ(csv, writeRouteCsv(e));
}

}  // namespace
}  // namespace pdm
