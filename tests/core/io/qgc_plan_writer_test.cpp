// SPDX-License-Identifier: GPL-3.0-or-later
// The .plan writer against the rules of QGroundControl's loaders (PlanMasterController, MissionController,
// SimpleMissionItem, JsonHelper): required keys with their JSON types, exactly 7 params, NaN as null,
// booleans, the three altitude keys together, sequence numbers, no take-off, RTL or land at the end.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "io/geodesy.h"
#include "io/route_export.h"
#include "route_export_test_support.h"

namespace pdm {
namespace {

using nlohmann::json;
using test::exportOf;

json planJson(bool land = false, Firmware firmware = Firmware::ArduPilot) {
  RouteExport e = exportOf(RouteFormat::QgcPlan, land);
  e.options.firmware = firmware;
  return json::parse(writeQgcPlan(e));  // strict parser: NaN or a trailing comma would throw
}

void expectKey(const json& j, const std::string& key, json::value_t type, const std::string& where) {
  ASSERT_TRUE(j.contains(key)) << where << ": missing " << key;
  const json& v = j.at(key);
  if (type == json::value_t::number_float)
    EXPECT_TRUE(v.is_number()) << where << "/" << key << " is " << v.type_name();
  else if (type == json::value_t::number_integer)
    EXPECT_TRUE(v.is_number_integer()) << where << "/" << key << " is " << v.type_name();
  else
    EXPECT_EQ(v.type(), type) << where << "/" << key << " is " << v.type_name();
}

TEST(QgcPlanWriter, TopLevelKeysArePresentAndTyped) {
  const json j = planJson();
  expectKey(j, "fileType", json::value_t::string, "");
  expectKey(j, "version", json::value_t::number_integer, "");
  expectKey(j, "groundStation", json::value_t::string, "");
  expectKey(j, "mission", json::value_t::object, "");
  expectKey(j, "geoFence", json::value_t::object, "");
  expectKey(j, "rallyPoints", json::value_t::object, "");
  EXPECT_EQ(j["fileType"], "Plan");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["geoFence"], json::parse(R"({"version": 2, "circles": [], "polygons": []})"));
  EXPECT_EQ(j["rallyPoints"], json::parse(R"({"version": 2, "points": []})"));
}

TEST(QgcPlanWriter, MissionKeysArePresentAndTyped) {
  const json m = planJson()["mission"];
  expectKey(m, "version", json::value_t::number_integer, "/mission");
  expectKey(m, "firmwareType", json::value_t::number_integer, "/mission");
  expectKey(m, "vehicleType", json::value_t::number_integer, "/mission");
  expectKey(m, "cruiseSpeed", json::value_t::number_float, "/mission");
  expectKey(m, "hoverSpeed", json::value_t::number_float, "/mission");
  expectKey(m, "plannedHomePosition", json::value_t::array, "/mission");
  expectKey(m, "items", json::value_t::array, "/mission");
  EXPECT_EQ(m["version"], 2);
  EXPECT_EQ(m["vehicleType"], 1);
  EXPECT_EQ(m["firmwareType"], 3);
  EXPECT_DOUBLE_EQ(m["cruiseSpeed"].get<double>(), VehicleParams{}.cruise_speed_mps);
  const json home = m["plannedHomePosition"];
  ASSERT_EQ(home.size(), 3u);
  EXPECT_DOUBLE_EQ(home[0].get<double>(), 37.0860);
  EXPECT_DOUBLE_EQ(home[1].get<double>(), -76.3810);
  EXPECT_DOUBLE_EQ(home[2].get<double>(), 3.0);  // AMSL
}

TEST(QgcPlanWriter, FirmwareTypeAndCruiseSpeedFollowTheOptions) {
  EXPECT_EQ(planJson(false, Firmware::Px4)["mission"]["firmwareType"], 12);
  RouteExport e = exportOf(RouteFormat::QgcPlan);
  e.options.cruise_speed_mps = 27.5;
  EXPECT_DOUBLE_EQ(json::parse(writeQgcPlan(e))["mission"]["cruiseSpeed"].get<double>(), 27.5);
}

TEST(QgcPlanWriter, EveryItemHasTheRequiredKeysSevenParamsAndABoolean) {
  for (bool land : {false, true}) {
    const json items = planJson(land)["mission"]["items"];
    // 3 waypoints (final home excluded), each after a DO_CHANGE_SPEED to its airspeed (40, 35, 30 m/s;
    // home's 30 needs none), + RTL or land
    ASSERT_EQ(items.size(), 7u);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const json& it = items[i];
      const std::string where = "/mission/items/" + std::to_string(i);
      expectKey(it, "type", json::value_t::string, where);
      expectKey(it, "command", json::value_t::number_integer, where);
      expectKey(it, "frame", json::value_t::number_integer, where);
      expectKey(it, "params", json::value_t::array, where);
      expectKey(it, "autoContinue", json::value_t::boolean, where);
      expectKey(it, "doJumpId", json::value_t::number_integer, where);
      EXPECT_EQ(it["type"], "SimpleItem") << where;
      EXPECT_EQ(it["doJumpId"], static_cast<int>(i) + 1) << where << ": sequence numbers start at 1";
      ASSERT_EQ(it["params"].size(), 7u) << where;
      for (const json& p : it["params"]) EXPECT_TRUE(p.is_number() || p.is_null()) << where << ": " << p;
      // All three altitude keys or none (SimpleMissionItem::load rejects a partial set).
      const int n =
          it.contains("Altitude") + it.contains("AltitudeMode") + it.contains("AMSLAltAboveTerrain");
      EXPECT_TRUE(n == 0 || n == 3) << where << " has " << n << " of the 3 altitude keys";
      EXPECT_NE(it["command"], 22) << where << ": no take-off item, the aircraft is airborne";
    }
  }
}

TEST(QgcPlanWriter, WaypointItemsCarryTheRouteInOrderRelativeToHome) {
  const RouteExport e = exportOf(RouteFormat::QgcPlan);
  const json plan = json::parse(writeQgcPlan(e));
  json items = json::array();
  for (const json& it : plan["mission"]["items"])
    if (it["command"] == 16) items.push_back(it);
  ASSERT_EQ(items.size(), e.route.size() - 1);
  const LocalFrame frame(e.scenario.home);
  for (std::size_t i = 0; i + 1 < e.route.size(); ++i) {
    const Waypoint& w = *e.scenario.findWaypoint(e.route[i]);
    const GeodeticPoint g = frame.toGeodetic(w.x_m, w.y_m, w.z_m);
    const json& it = items[i];
    EXPECT_EQ(it["command"], 16);
    EXPECT_EQ(it["frame"], 3);
    EXPECT_DOUBLE_EQ(it["params"][4].get<double>(), g.lat_deg) << "waypoint " << w.id;
    EXPECT_DOUBLE_EQ(it["params"][5].get<double>(), g.lon_deg) << "waypoint " << w.id;
    EXPECT_DOUBLE_EQ(it["params"][6].get<double>(), w.z_m) << "relative altitude is z itself";
    EXPECT_EQ(it["AltitudeMode"], 1);
    EXPECT_DOUBLE_EQ(it["Altitude"].get<double>(), w.z_m);
    EXPECT_TRUE(it["params"][3].is_null()) << "yaw is NaN, written as null";
  }
}

TEST(QgcPlanWriter, NaNIsWrittenAsNullNeverAsText) {
  const std::string text = writeQgcPlan(exportOf(RouteFormat::QgcPlan));
  for (const char* bad : {"NaN", "nan", "Infinity", "inf"})
    EXPECT_EQ(text.find(bad), std::string::npos) << bad;
  EXPECT_NE(text.find("null"), std::string::npos);
}

TEST(QgcPlanWriter, EndsWithReturnToLaunchInTheMissionFrame) {
  const json last = planJson(false)["mission"]["items"].back();
  EXPECT_EQ(last["command"], 20);
  EXPECT_EQ(last["frame"], 2);
  EXPECT_FALSE(last.contains("Altitude"));
  EXPECT_EQ(last["params"], json::parse("[0, 0, 0, 0, 0, 0, 0]"));
}

TEST(QgcPlanWriter, LandEndsWithALandItemAtHome) {
  const json last = planJson(true)["mission"]["items"].back();
  EXPECT_EQ(last["command"], 21);
  EXPECT_EQ(last["frame"], 3);
  EXPECT_DOUBLE_EQ(last["params"][4].get<double>(), 37.0860);
  EXPECT_DOUBLE_EQ(last["params"][5].get<double>(), -76.3810);
  EXPECT_DOUBLE_EQ(last["params"][6].get<double>(), 0.0);
  EXPECT_EQ(last["AltitudeMode"], 1);
}

TEST(QgcPlanWriter, RouteStraightHomeHasTheSpeedOfTheReturnAndTheFinalItem) {
  RouteExport e = exportOf(RouteFormat::QgcPlan);
  e.route = {1};
  const json items = json::parse(writeQgcPlan(e))["mission"]["items"];
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0]["command"], 178);
  EXPECT_EQ(items[0]["params"], json::parse("[0, 30, -1, 0, 0, 0, 0]"));
  EXPECT_EQ(items[1]["command"], 20);
  EXPECT_EQ(items[1]["doJumpId"], 2);
}

}  // namespace
}  // namespace pdm
