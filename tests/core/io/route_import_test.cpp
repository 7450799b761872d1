// SPDX-License-Identifier: GPL-3.0-or-later
// Import of .plan and .waypoints: export -> import round trips within 1 mm, errors that name the key or the
// line for foreign and broken files, each required key removed in turn, notes for skipped items, and the
// scenario made from an import.
#include "io/route_import.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "io/route_export.h"
#include "io/scenario_io.h"
#include "io_test_support.h"
#include "route_export_test_support.h"

namespace pdm {
namespace {

using nlohmann::json;
using test::describe;
using test::exportOf;

std::string planText(bool land = false) {
  return writeQgcPlan(exportOf(RouteFormat::QgcPlan, land));
}

void expectRoundTrip(const RouteExport& e, const RouteImportResult& r, double tolerance_m) {
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  ASSERT_EQ(r.waypoints.size(), e.route.size() - 1);
  for (std::size_t i = 0; i + 1 < e.route.size(); ++i) {
    const Waypoint& w = *e.scenario.findWaypoint(e.route[i]);
    EXPECT_NEAR(r.waypoints[i].position.x_m, w.x_m, tolerance_m) << "waypoint " << w.id;
    EXPECT_NEAR(r.waypoints[i].position.y_m, w.y_m, tolerance_m) << "waypoint " << w.id;
    EXPECT_NEAR(r.waypoints[i].position.z_m, w.z_m, tolerance_m) << "waypoint " << w.id;
  }
}

// --- round trips ---------------------------------------------------------------------------------------

TEST(RouteImport, PlanRoundTripKeepsPositionsWithinAMillimetre) {
  for (bool land : {false, true}) {
    const RouteExport e = exportOf(RouteFormat::QgcPlan, land);
    const RouteImportResult r = parsePlanText(writeQgcPlan(e));
    expectRoundTrip(e, r, 1e-3);
    EXPECT_EQ(r.home, e.scenario.home);
    ASSERT_EQ(r.notes.size(), 1u) << "the final RTL or land item (the speed changes are understood)";
    EXPECT_EQ(r.notes[0].path, "/mission/items/6");
  }
}

TEST(RouteImport, WaypointsRoundTripKeepsPositionsWithinAMillimetre) {
  // Home 37.086, -76.381 is exact in 8 decimals; each waypoint's rounding is at most 0.56 mm.
  const RouteExport e = exportOf(RouteFormat::Waypoints);
  const RouteImportResult r = parseWaypointsText(writeWaypointsFile(e));
  expectRoundTrip(e, r, 1e-3);
  EXPECT_EQ(r.home, e.scenario.home);
  EXPECT_EQ(r.waypoints[0].source, "line 4") << "after home (line 2) and the first DO_CHANGE_SPEED (line 3)";
}

TEST(RouteImport, WaypointsRoundTripWithAHomeThatEightDecimalsRound) {
  // Home and waypoint each move by up to 0.56 mm north (1e-8 deg / 2), so relative positions by up to 1.1 mm.
  RouteExport e = exportOf(RouteFormat::Waypoints);
  e.scenario.home = {47.123456789123, 8.987654321987, 512.25};
  expectRoundTrip(e, parseWaypointsText(writeWaypointsFile(e)), 1.2e-3);
}

TEST(RouteImport, AmslFrameIsConvertedToHeightAboveHome) {
  const std::string text =
      "QGC WPL 110\n"
      "0\t1\t0\t16\t0\t0\t0\t0\t37.086\t-76.381\t3\t1\n"
      "1\t0\t0\t16\t0\t0\t0\t0\t37.09\t-76.38\t503\t1\n";
  const RouteImportResult r = parseWaypointsText(text);
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  ASSERT_EQ(r.waypoints.size(), 1u);
  EXPECT_NEAR(r.waypoints[0].position.z_m, 500.0, 1e-9);
  EXPECT_GT(r.waypoints[0].position.y_m, 400.0);  // 0.004 deg north
}

// --- .plan: foreign or broken files ---------------------------------------------------------------------

TEST(RouteImport, PlanThatIsNotJsonIsAnError) {
  const RouteImportResult r = parsePlanText("QGC WPL 110\n0\t1\t0\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.issues[0].path, "");
}

TEST(RouteImport, PlanWithAnotherFileTypeNamesTheKey) {
  json j = json::parse(planText());
  j["fileType"] = "pdm-scenario";
  const RouteImportResult r = parsePlanText(j.dump());
  EXPECT_ISSUE(r.issues, "/fileType", "must be \"Plan\"");
}

TEST(RouteImport, PlanWithANewerVersionSaysSo) {
  json j = json::parse(planText());
  j["version"] = 7;
  EXPECT_ISSUE(parsePlanText(j.dump()).issues, "/version", "newer");
  j = json::parse(planText());
  j["mission"]["version"] = 1;
  EXPECT_ISSUE(parsePlanText(j.dump()).issues, "/mission/version", "must be 2");
}

TEST(RouteImport, PlanRequiredKeysRemovedInTurnAreNamed) {
  for (const char* key : {"fileType", "version", "mission"}) {
    json j = json::parse(planText());
    j.erase(key);
    EXPECT_ISSUE(parsePlanText(j.dump()).issues, std::string("/") + key, "required key missing");
  }
  for (const char* key : {"version", "plannedHomePosition", "items"}) {
    json j = json::parse(planText());
    j["mission"].erase(key);
    EXPECT_ISSUE(parsePlanText(j.dump()).issues, std::string("/mission/") + key, "required key missing");
  }
  for (const char* key : {"type", "command", "frame", "params", "autoContinue"}) {
    json j = json::parse(planText());
    j["mission"]["items"][1].erase(key);
    EXPECT_ISSUE(parsePlanText(j.dump()).issues, std::string("/mission/items/1/") + key,
                 "required key missing");
  }
}

TEST(RouteImport, PlanItemTypesAreChecked) {
  // Item 1 is the first waypoint (item 0 its DO_CHANGE_SPEED).
  json j = json::parse(planText());
  j["mission"]["items"][1]["params"].erase(6);
  EXPECT_ISSUE(parsePlanText(j.dump()).issues, "/mission/items/1/params", "exactly 7");

  j = json::parse(planText());
  j["mission"]["items"][1]["params"][4] = "37.1";
  EXPECT_ISSUE(parsePlanText(j.dump()).issues, "/mission/items/1/params/4", "number or null");

  j = json::parse(planText());
  j["mission"]["items"][1]["params"][5] = nullptr;  // NaN longitude
  EXPECT_ISSUE(parsePlanText(j.dump()).issues, "/mission/items/1/params/5", "longitude");

  j = json::parse(planText());
  j["mission"]["items"][1]["autoContinue"] = 1;
  EXPECT_ISSUE(parsePlanText(j.dump()).issues, "/mission/items/1/autoContinue", "JSON boolean");

  j = json::parse(planText());
  j["mission"]["items"][1]["command"] = 16.5;
  EXPECT_ISSUE(parsePlanText(j.dump()).issues, "/mission/items/1/command", "integer");

  j = json::parse(planText());
  j["mission"]["items"][2]["type"] = "Waypoint";
  EXPECT_ISSUE(parsePlanText(j.dump()).issues, "/mission/items/2/type", "SimpleItem");

  j = json::parse(planText());
  j["mission"]["plannedHomePosition"] = json::array({37.0, -76.0});
  EXPECT_ISSUE(parsePlanText(j.dump()).issues, "/mission/plannedHomePosition", "[lat, lon, alt AMSL]");
}

TEST(RouteImport, PlanTerrainFrameIsANoteUnlessStrictAndUnknownFramesAreErrors) {
  json j = json::parse(planText());
  j["mission"]["items"][1]["frame"] = 10;  // the first waypoint (item 0 is its DO_CHANGE_SPEED)
  const RouteImportResult r = parsePlanText(j.dump());
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  EXPECT_ISSUE(r.notes, "/mission/items/1", "taken above home");
  EXPECT_NEAR(r.waypoints[0].position.z_m, j["mission"]["items"][1]["params"][6].get<double>(), 1e-9);
  EXPECT_ISSUE(parsePlanText(j.dump(), {true}).issues, "/mission/items/1", "terrain");
  j["mission"]["items"][1]["frame"] = 1;  // MAV_FRAME_LOCAL_NED
  EXPECT_ISSUE(parsePlanText(j.dump()).issues, "/mission/items/1", "frame 1 is not supported");
}

TEST(RouteImport, PlanHomeAtZeroZeroIsAnError) {
  json j = json::parse(planText());
  j["mission"]["plannedHomePosition"] = json::array({0, 0, 0});
  EXPECT_ISSUE(parsePlanText(j.dump()).issues, "/mission/plannedHomePosition", "0, 0");
}

TEST(RouteImport, PlanItemsWithoutAPositionAreSkippedWithANote) {
  json j = json::parse(planText());
  json takeoff = j["mission"]["items"][1];
  takeoff["command"] = 22;
  json speed = j["mission"]["items"][1];
  speed["command"] = 178;  // DO_CHANGE_SPEED of speed 0: no change
  json survey = {{"type", "ComplexItem"}, {"complexItemType", "survey"}};
  auto& items = j["mission"]["items"];
  items.insert(items.begin(), takeoff);
  items.insert(items.begin() + 2, speed);
  items.insert(items.begin() + 3, survey);
  const RouteImportResult r = parsePlanText(j.dump());
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  EXPECT_EQ(r.waypoints.size(), 3u);
  EXPECT_ISSUE(r.notes, "/mission/items/0", "take-off");
  EXPECT_ISSUE(r.notes, "/mission/items/2", "DO_CHANGE_SPEED without a speed");
  EXPECT_ISSUE(r.notes, "/mission/items/3", "complex item (survey)");
}

TEST(RouteImport, PlanWithoutWaypointsIsAnError) {
  RouteExport e = exportOf(RouteFormat::QgcPlan);
  e.route = {1};
  EXPECT_ISSUE(parsePlanText(writeQgcPlan(e)).issues, "", "no waypoint");
}

TEST(RouteImport, HostilePlanInputNeverCrashes) {
  for (const std::string& text :
       {std::string(""), std::string("[]"), std::string("null"), std::string(100, '['),
        std::string("{\"fileType\": \"Plan\", \"version\": 1, \"mission\": []}"),
        std::string("{\"fileType\": \"Plan\", \"version\": 1, \"mission\": "
                    "{\"version\": 2, \"plannedHomePosition\": [1e400, 0, 0], \"items\": 5}}"),
        std::string("\x01\x02\x03", 3)}) {
    const RouteImportResult r = parsePlanText(text);
    EXPECT_FALSE(r.ok()) << text.substr(0, 40);
    EXPECT_FALSE(r.issues.empty());
  }
}

// --- .waypoints: foreign or broken files ----------------------------------------------------------------

const std::string kHomeRow = "0\t1\t0\t16\t0\t0\t0\t0\t37.086\t-76.381\t3\t1\n";

TEST(RouteImport, WaypointsHeaderMustBeQgcWpl110) {
  const RouteImportResult r = parseWaypointsText("QGC WPL 120\n" + kHomeRow);
  EXPECT_ISSUE(r.issues, "line 1", "QGC WPL 110");
  EXPECT_ISSUE(parseWaypointsText("{\"fileType\": \"Plan\"}").issues, "line 1", "not a QGC WPL 110");
  EXPECT_ISSUE(parseWaypointsText("").issues, "", "empty");
}

TEST(RouteImport, WaypointsLineWithElevenFieldsNamesTheLine) {
  const RouteImportResult r =
      parseWaypointsText("QGC WPL 110\n" + kHomeRow + "1\t0\t3\t16\t0\t0\t0\t0\t37.09\t-76.38\t100\n");
  EXPECT_ISSUE(r.issues, "line 3", "found 11");
}

TEST(RouteImport, WaypointsNonNumericFieldNamesLineAndField) {
  const RouteImportResult r =
      parseWaypointsText("QGC WPL 110\n" + kHomeRow + "1\t0\t3\t16\t0\t0\t0\t0\tabc\t-76.38\t100\t1\n");
  EXPECT_ISSUE(r.issues, "line 3", "field 9 (lat) must be a number (found \"abc\")");
}

TEST(RouteImport, WaypointsIntegerFieldsMustBeIntegers) {
  // pymavlink's int() refuses "16.0"; so does the importer, naming the field.
  const RouteImportResult r =
      parseWaypointsText("QGC WPL 110\n" + kHomeRow + "1\t0\t3\t16.0\t0\t0\t0\t0\t37.09\t-76.38\t100\t1\n");
  EXPECT_ISSUE(r.issues, "line 3", "field 4 (command) must be an integer");
}

TEST(RouteImport, WaypointsDecimalCommaIsAnError) {
  const RouteImportResult r =
      parseWaypointsText("QGC WPL 110\n" + kHomeRow + "1\t0\t3\t16\t0\t0\t0\t0\t37,09\t-76.38\t100\t1\n");
  EXPECT_ISSUE(r.issues, "line 3", "field 9 (lat)");
}

TEST(RouteImport, WaypointsAcceptsCrLfSpacesBlankLinesAndComments) {
  const std::string text =
      "QGC WPL 110\r\n"
      "0 1 0 16 0 0 0 0 37.086 -76.381 3 1\r\n"
      "# a comment, as pymavlink writes\r\n"
      "\r\n"
      "1\t0\t3\t16\t0\t0\t0\t0\t37.09\t-76.38\t100\t1\r\n";
  const RouteImportResult r = parseWaypointsText(text);
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  ASSERT_EQ(r.waypoints.size(), 1u);
  EXPECT_EQ(r.waypoints[0].source, "line 5");
}

TEST(RouteImport, WaypointsRangeErrorsNameTheLine) {
  const std::string rows = "QGC WPL 110\n" + kHomeRow +
                           "1\t0\t3\t16\t0\t0\t0\t0\t95\t-76.38\t100\t1\n"
                           "2\t0\t3\t16\t0\t0\t0\t0\t55.0\t-76.38\t100\t1\n"
                           "3\t0\t3\t16\t0\t0\t0\t0\t37.09\t-76.38\t25000\t1\n"
                           "4\t0\t10\t16\t0\t0\t0\t0\t37.09\t-76.38\t100\t1\n";
  const RouteImportResult r = parseWaypointsText(rows);
  EXPECT_ISSUE(r.issues, "line 3", "latitude must be in [-90, 90]");
  EXPECT_ISSUE(r.issues, "line 4", "km from home");
  EXPECT_ISSUE(r.issues, "line 5", "must be in [-500, 20000]");
  EXPECT_ISSUE(r.notes, "line 6", "taken above home");
  EXPECT_ISSUE(parseWaypointsText(rows, {true}).issues, "line 6", "terrain");
}

TEST(RouteImport, WaypointsHomeAtZeroZeroIsAnError) {
  const RouteImportResult r = parseWaypointsText(
      "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t0\t0\t0\t1\n1\t0\t3\t16\t0\t0\t0\t0\t37.09\t-76.38\t100\t1\n");
  EXPECT_ISSUE(r.issues, "line 2", "0, 0");
}

TEST(RouteImport, HostileWaypointsInputNeverCrashes) {
  for (const std::string& text :
       {std::string("QGC WPL 110"), std::string("QGC WPL 110\n\n\n"),
        std::string("QGC WPL 110\n") + std::string(5000, '\t'),
        std::string("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\tnan\tinf\t3\t1\n"),
        std::string("QGC WPL 110\n99999999999999999999\t1\t0\t16\t0\t0\t0\t0\t1\t1\t3\t1\n"),
        std::string("\x00\x01\x02", 3)}) {
    const RouteImportResult r = parseWaypointsText(text);
    EXPECT_FALSE(r.ok()) << text.substr(0, 40);
  }
}

TEST(RouteImport, FileWithAnotherExtensionIsRefused) {
  EXPECT_ISSUE(importRouteFile("mission.kml").issues, "", "expected .plan");
  EXPECT_FALSE(importRouteFile("/no/such/file.plan").ok());
}

// --- scenario from an import ----------------------------------------------------------------------------

TEST(RouteImport, ScenarioFromImportIsValidWithHomeFirstAndTheRouteThroughEveryWaypoint) {
  const RouteImportResult r = parsePlanText(planText());
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  ScenarioFromImportOptions o;
  o.name = "imported";
  o.reward = 7.5;
  const Scenario s = scenarioFromImport(r, o);
  ASSERT_EQ(s.waypoints.size(), 4u);
  EXPECT_EQ(s.waypoints[0].id, 1);
  EXPECT_EQ(s.waypoints[0].name, "Home");
  EXPECT_EQ(s.waypoints[0].x_m, 0.0);
  EXPECT_EQ(s.waypoints[1].id, 2);
  EXPECT_EQ(s.waypoints[1].name, "WP 2") << "its item's sequence number (after a DO_CHANGE_SPEED)";
  EXPECT_EQ(s.waypoints[1].x_m, -2300.0) << "rounded to 0.1 mm";
  EXPECT_EQ(s.waypoints[3].reward, 7.5);
  EXPECT_EQ(s.waypoints[3].airspeed_mps, 30.0) << "the DO_CHANGE_SPEED before it";
  EXPECT_EQ(s.initial_route, (std::vector<int>{1, 2, 3, 4, 1}));
  EXPECT_TRUE(s.faults.empty());
  EXPECT_EQ(s.home, r.home);
  const ScenarioLoadResult check = parseScenarioText(writeScenarioText(s), test::kDataDir);
  EXPECT_TRUE(check.ok()) << describe(check.issues);
}

}  // namespace
}  // namespace pdm
