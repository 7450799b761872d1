// SPDX-License-Identifier: GPL-3.0-or-later
// Geofences, rally points, airspeeds and detours in the ground-station exports (docs/formats.md):
// QGroundControl's geoFence / rallyPoints version 2 written and read back, the round trip .plan -> scenario
// -> .plan within 1e-7 degrees, DO_CHANGE_SPEED before each leg at a new airspeed, detour points as waypoint
// items, and a land item at the rally point a route ends at.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/route_export.h"
#include "io/route_import.h"
#include "io_test_support.h"
#include "route_export_test_support.h"

namespace pdm {
namespace {

using nlohmann::json;
using test::describe;
using test::exportOf;

RouteExport fencedExport() {
  RouteExport e = exportOf(RouteFormat::QgcPlan);
  Geofence f;
  f.margin_m = 30;
  f.polygons.push_back({false, {{1000, 1000}, {1600, 1000}, {1300, 1700}}});
  f.polygons.push_back({true, {{-8000, -8000}, {15000, -8000}, {15000, 8000}, {-8000, 8000}}});
  f.circles.push_back({false, -1200, 2500, 350.5});
  e.scenario.geofence = f;
  e.scenario.rally_points = {{101, "Field B", 2800, 3000, 12.5}, {102, "", -600, -900, 0}};
  return e;
}

std::vector<json> commands(const json& items, int command) {
  std::vector<json> out;
  for (const json& it : items)
    if (it["command"] == command) out.push_back(it);
  return out;
}

TEST(PlanFences, GeoFenceAndRallyPointsAreWrittenAsQgroundcontrolSavesThem) {
  const json plan = json::parse(writeQgcPlan(fencedExport()));
  const json& fence = plan["geoFence"];
  EXPECT_EQ(fence["version"], 2);
  ASSERT_EQ(fence["polygons"].size(), 2u);
  EXPECT_EQ(fence["polygons"][0]["inclusion"], false);
  EXPECT_EQ(fence["polygons"][0]["version"], 1);
  ASSERT_EQ(fence["polygons"][0]["polygon"].size(), 3u);
  EXPECT_EQ(fence["polygons"][0]["polygon"][0].size(), 2u) << "[lat, lon]";
  EXPECT_EQ(fence["polygons"][1]["inclusion"], true);
  ASSERT_EQ(fence["circles"].size(), 1u);
  EXPECT_EQ(fence["circles"][0]["circle"]["radius"], 350.5);
  EXPECT_EQ(fence["circles"][0]["circle"]["center"].size(), 2u);
  EXPECT_EQ(plan["rallyPoints"]["version"], 2);
  ASSERT_EQ(plan["rallyPoints"]["points"].size(), 2u);
  EXPECT_EQ(plan["rallyPoints"]["points"][0][2], 12.5) << "altitude relative to home";
}

TEST(PlanFences, PlanToScenarioToPlanKeepsZonesAndRallyPointsWithin1e7Degrees) {
  const json first = json::parse(writeQgcPlan(fencedExport()));
  const RouteImportResult r = parsePlanText(first.dump());
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  ASSERT_TRUE(r.geofence);
  const Scenario s = scenarioFromImport(r, {});
  ASSERT_EQ(s.rally_points.size(), 2u);
  EXPECT_EQ(s.rally_points[0].id, 101) << "rally ids above every waypoint id";
  EXPECT_NEAR(s.rally_points[0].x_m, 2800, 1e-3);
  RouteExport again;
  again.scenario = s;
  again.route = {1};
  const json second = json::parse(writeQgcPlan(again));
  const json &f1 = first["geoFence"], &f2 = second["geoFence"];
  ASSERT_EQ(f1["polygons"].size(), f2["polygons"].size());
  for (std::size_t i = 0; i < f1["polygons"].size(); ++i) {
    EXPECT_EQ(f1["polygons"][i]["inclusion"], f2["polygons"][i]["inclusion"]);
    ASSERT_EQ(f1["polygons"][i]["polygon"].size(), f2["polygons"][i]["polygon"].size());
    for (std::size_t k = 0; k < f1["polygons"][i]["polygon"].size(); ++k)
      for (int c = 0; c < 2; ++c)
        EXPECT_NEAR(f1["polygons"][i]["polygon"][k][c].get<double>(),
                    f2["polygons"][i]["polygon"][k][c].get<double>(), 1e-7);
  }
  for (int c = 0; c < 2; ++c)
    EXPECT_NEAR(f1["circles"][0]["circle"]["center"][c].get<double>(),
                f2["circles"][0]["circle"]["center"][c].get<double>(), 1e-7);
  EXPECT_NEAR(f1["circles"][0]["circle"]["radius"].get<double>(),
              f2["circles"][0]["circle"]["radius"].get<double>(), 1e-4);
  EXPECT_EQ(f1["circles"][0]["inclusion"], f2["circles"][0]["inclusion"]);
  const json &r1 = first["rallyPoints"]["points"], &r2 = second["rallyPoints"]["points"];
  ASSERT_EQ(r1.size(), r2.size());
  for (std::size_t i = 0; i < r1.size(); ++i) {
    EXPECT_NEAR(r1[i][0].get<double>(), r2[i][0].get<double>(), 1e-7);
    EXPECT_NEAR(r1[i][1].get<double>(), r2[i][1].get<double>(), 1e-7);
    EXPECT_NEAR(r1[i][2].get<double>(), r2[i][2].get<double>(), 1e-3);
  }
}

TEST(PlanFences, MalformedZonesNameTheirKey) {
  json plan = json::parse(writeQgcPlan(fencedExport()));
  plan["geoFence"]["polygons"][0].erase("inclusion");
  plan["geoFence"]["circles"][0]["circle"].erase("radius");
  plan["rallyPoints"]["points"][1] = json::array({37.0});
  const RouteImportResult r = parsePlanText(plan.dump());
  EXPECT_ISSUE(r.issues, "/geoFence/polygons/0/inclusion", "");
  EXPECT_ISSUE(r.issues, "/geoFence/circles/0/circle/radius", "");
  EXPECT_ISSUE(r.issues, "/rallyPoints/points/1", "[lat, lon, alt]");
  json v3 = json::parse(writeQgcPlan(fencedExport()));
  v3["geoFence"]["version"] = 3;
  EXPECT_ISSUE(parsePlanText(v3.dump()).issues, "/geoFence/version", "must be 2");
}

TEST(PlanFences, RallyPointsOfVersion3CarryTheirFrame) {
  json plan = json::parse(writeQgcPlan(fencedExport()));
  const json p = plan["rallyPoints"]["points"][0];
  json points = json::array();
  json amsl = json::object(), relative = json::object();
  amsl["coordinate"] = json::array({p[0], p[1], 15.5});
  amsl["frame"] = 0;
  relative["coordinate"] = json::array({p[0], p[1], 20});
  relative["frame"] = 3;
  points.push_back(amsl);
  points.push_back(relative);
  plan["rallyPoints"] = json::object();
  plan["rallyPoints"]["version"] = 3;
  plan["rallyPoints"]["points"] = points;
  const RouteImportResult r = parsePlanText(plan.dump());
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  ASSERT_EQ(r.rally_points.size(), 2u);
  EXPECT_NEAR(r.rally_points[0].position.z_m, 12.5, 1e-9) << "15.5 m AMSL over a home at 3 m";
  EXPECT_NEAR(r.rally_points[1].position.z_m, 20.0, 1e-9);
}

TEST(PlanFences, DoChangeSpeedPrecedesEachLegAtANewAirspeed) {
  RouteExport e = exportOf(RouteFormat::QgcPlan);
  e.route = {2, 1234, 3, 1};  // 30, 35, 40 m/s, home 30
  const json items = json::parse(writeQgcPlan(e))["mission"]["items"];
  std::vector<std::pair<int, double>> seen;
  for (const json& it : items)
    seen.push_back({it["command"], it["command"] == 178 ? it["params"][1].get<double>() : 0.0});
  const std::vector<std::pair<int, double>> expected{{178, 30}, {16, 0}, {178, 35}, {16, 0},
                                                     {178, 40}, {16, 0}, {178, 30}, {20, 0}};
  EXPECT_EQ(seen, expected);
  for (const json& it : commands(items, 178)) {
    EXPECT_EQ(it["frame"], 2);
    EXPECT_EQ(it["params"][0], 0) << "speed type: airspeed";
    EXPECT_EQ(it["params"][2], -1) << "throttle unchanged";
    EXPECT_FALSE(it.contains("Altitude"));
  }
  // Two waypoints in a row at one speed: one change for both (30 for 2 and 1234, 40, 30 home).
  e.scenario.waypoints[3].airspeed_mps = 30;
  EXPECT_EQ(commands(json::parse(writeQgcPlan(e))["mission"]["items"], 178).size(), 3u);
}

TEST(PlanFences, ImportedSpeedsSetTheWaypointsAirspeeds) {
  for (RouteFormat format : {RouteFormat::QgcPlan, RouteFormat::Waypoints}) {
    RouteExport e = exportOf(format);
    e.route = {2, 1234, 3, 1};
    const RouteImportResult r = format == RouteFormat::QgcPlan ? parsePlanText(writeQgcPlan(e))
                                                               : parseWaypointsText(writeWaypointsFile(e));
    ASSERT_TRUE(r.ok()) << describe(r.issues);
    ASSERT_EQ(r.waypoints.size(), 3u);
    EXPECT_EQ(r.waypoints[0].airspeed_mps, 30.0);
    EXPECT_EQ(r.waypoints[1].airspeed_mps, 35.0);
    EXPECT_EQ(r.waypoints[2].airspeed_mps, 40.0);
    ScenarioFromImportOptions o;
    o.vehicle = *bundledVehicle("edge540");
    const Scenario s = scenarioFromImport(r, o);
    EXPECT_EQ(s.waypoints[2].airspeed_mps, 35.0);
  }
}

TEST(PlanFences, DetourPointsAreWaypointItemsBeforeTheirLegsTarget) {
  RouteExport e = fencedExport();
  e.route = {2, 1};
  e.detours = {{{900, 1200, 200}, {950, 2000, 350}}, {{200, 900, 100}}};
  const json items = json::parse(writeQgcPlan(e))["mission"]["items"];
  const std::vector<json> wps = commands(items, 16);
  ASSERT_EQ(wps.size(), 4u) << "2 detour points, waypoint 2, 1 detour point on the way home";
  EXPECT_EQ(wps[0]["params"][6], 200.0);
  EXPECT_EQ(wps[1]["params"][6], 350.0);
  EXPECT_EQ(wps[2]["params"][6], 450.0) << "waypoint 2";
  EXPECT_EQ(wps[3]["params"][6], 100.0);
  EXPECT_EQ(items[0]["command"], 178) << "the speed comes before the leg's detour points";
  EXPECT_EQ(items.back()["command"], 20);
  e.detours.pop_back();
  EXPECT_TRUE(routeExportProblem(e));
}

TEST(PlanFences, ARouteEndingAtARallyPointEndsWithALandItemThere) {
  RouteExport e = fencedExport();
  e.route = {2, 101};
  for (RouteFormat format : {RouteFormat::QgcPlan, RouteFormat::Waypoints}) {
    e.options.format = format;
    ASSERT_FALSE(routeExportProblem(e));
    const RouteImportResult r = format == RouteFormat::QgcPlan ? parsePlanText(writeRouteText(e))
                                                               : parseWaypointsText(writeRouteText(e));
    ASSERT_TRUE(r.ok()) << describe(r.issues);
    EXPECT_EQ(r.waypoints.size(), 1u) << "the land item is not a waypoint";
  }
  const json items = json::parse(writeQgcPlan(e))["mission"]["items"];
  const json& last = items.back();
  EXPECT_EQ(last["command"], 21);
  const LocalFrame frame(e.scenario.home);
  const GeodeticPoint g = frame.toGeodetic(2800, 3000, 12.5);
  EXPECT_DOUBLE_EQ(last["params"][4].get<double>(), g.lat_deg);
  EXPECT_DOUBLE_EQ(last["params"][5].get<double>(), g.lon_deg);
  EXPECT_EQ(last["params"][6], 12.5);
  const auto rows = test::splitLines(writeWaypointsFile(e));
  EXPECT_EQ(test::splitOn(rows.back(), '\t')[3], "21");
  EXPECT_NE(writeKml(e).find("land at rally point 101"), std::string::npos);
  EXPECT_NE(writeGeoJson(e).find("land_at_rally"), std::string::npos);
  e.route = {101, 2, 1};
  EXPECT_TRUE(routeExportProblem(e));
  e.route = {2, 999};
  EXPECT_TRUE(routeExportProblem(e));
}

}  // namespace
}  // namespace pdm
