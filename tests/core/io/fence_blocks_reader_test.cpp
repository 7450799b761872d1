// SPDX-License-Identifier: GPL-3.0-or-later
// The scenario keys of docs/formats.md#geofences-and-rally-points-geofence-rally_points (`geofence`, `rally_points`): values, defaults, each rule named
// under its JSON pointer, and a save that loads back equal.
#include "io/fence_blocks_reader.h"

#include <gtest/gtest.h>

#include "io/scenario_io.h"
#include "io_test_support.h"

namespace pdm {
namespace {

using nlohmann::json;
using test::describe;
using test::paperScenarioJson;
using test::parseScenario;

json fencedPaper() {
  json j = paperScenarioJson();
  j["geofence"] = json::parse(R"({
    "margin_m": 50,
    "polygons": [
      {"inclusion": false, "points": [{"x_m": 2000, "y_m": 0}, {"x_m": 3000, "y_m": 0}, {"x_m": 2500, "y_m": 800}]},
      {"inclusion": true, "points": [{"x_m": -9000, "y_m": -9000}, {"x_m": 9000, "y_m": -9000},
                                     {"x_m": 9000, "y_m": 9000}, {"x_m": -9000, "y_m": 9000}]}
    ],
    "circles": [{"inclusion": false, "x_m": -1000, "y_m": 3000, "radius_m": 300}]
  })");
  j["rally_points"] = json::parse(R"([
    {"id": 101, "name": "Field B", "x_m": 2800, "y_m": 3000, "z_m": 0},
    {"id": 102, "x_m": -500, "y_m": -800, "z_m": 10}
  ])");
  return j;
}

TEST(FenceBlocksReader, ReadsZonesAndRallyPoints) {
  const auto r = parseScenario(fencedPaper());
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  const Scenario& s = *r.scenario;
  ASSERT_TRUE(s.geofence);
  EXPECT_EQ(s.geofence->margin_m, 50.0);
  ASSERT_EQ(s.geofence->polygons.size(), 2u);
  EXPECT_FALSE(s.geofence->polygons[0].inclusion);
  EXPECT_EQ(s.geofence->polygons[0].points[2], (FencePoint{2500, 800}));
  EXPECT_TRUE(s.geofence->polygons[1].inclusion);
  ASSERT_EQ(s.geofence->circles.size(), 1u);
  EXPECT_EQ(s.geofence->circles[0], (FenceCircle{false, -1000, 3000, 300}));
  ASSERT_EQ(s.rally_points.size(), 2u);
  EXPECT_EQ(s.rally_points[0], (RallyPoint{101, "Field B", 2800, 3000, 0}));
  EXPECT_EQ(s.findRallyPoint(102)->z_m, 10.0);
  EXPECT_EQ(s.findRallyPoint(3), nullptr);
}

TEST(FenceBlocksReader, KeysAreOptionalAndAbsentMeansNone) {
  const auto r = parseScenario(paperScenarioJson());
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.scenario->geofence);
  EXPECT_TRUE(r.scenario->rally_points.empty());
  json j = paperScenarioJson();
  j["geofence"] = json::object();
  const auto e = parseScenario(j);
  ASSERT_TRUE(e.ok()) << describe(e.issues);
  EXPECT_EQ(e.scenario->geofence->margin_m, 0.0);
  EXPECT_TRUE(e.scenario->geofence->empty());
}

TEST(FenceBlocksReader, SaveLoadsBackEqual) {
  const auto r = parseScenario(fencedPaper());
  ASSERT_TRUE(r.ok());
  const auto again = parseScenarioText(writeScenarioText(*r.scenario), test::kDataDir);
  ASSERT_TRUE(again.ok()) << describe(again.issues);
  EXPECT_EQ(*again.scenario, *r.scenario);
}

TEST(FenceBlocksReader, MalformedZonesNameTheirKey) {
  json j = fencedPaper();
  j["geofence"]["polygons"][0]["points"].erase(2);
  j["geofence"]["polygons"][1]["points"] = json::parse(
      R"([{"x_m": -9000, "y_m": -9000}, {"x_m": 9000, "y_m": 9000}, {"x_m": 9000, "y_m": -9000}, {"x_m": -9000, "y_m": 9000}])");
  j["geofence"]["circles"][0]["radius_m"] = 0;
  j["geofence"]["margin_m"] = -1;
  const auto r = parseScenario(j);
  EXPECT_FALSE(r.ok());
  EXPECT_ISSUE(r.issues, "/geofence/polygons/0/points", "at least 3 points");
  EXPECT_ISSUE(r.issues, "/geofence/polygons/1/points", "cross");
  EXPECT_ISSUE(r.issues, "/geofence/circles/0/radius_m", "");
  EXPECT_ISSUE(r.issues, "/geofence/margin_m", "");
}

TEST(FenceBlocksReader, RemovingEachRequiredKeyNamesIt) {
  for (const char* key : {"inclusion", "points"}) {
    json j = fencedPaper();
    j["geofence"]["polygons"][0].erase(key);
    EXPECT_ISSUE(parseScenario(j).issues, "/geofence/polygons/0/" + std::string(key), "") << key;
  }
  for (const char* key : {"inclusion", "x_m", "y_m", "radius_m"}) {
    json j = fencedPaper();
    j["geofence"]["circles"][0].erase(key);
    EXPECT_ISSUE(parseScenario(j).issues, "/geofence/circles/0/" + std::string(key), "") << key;
  }
  for (const char* key : {"id", "x_m", "y_m", "z_m"}) {
    json j = fencedPaper();
    j["rally_points"][0].erase(key);
    EXPECT_ISSUE(parseScenario(j).issues, "/rally_points/0/" + std::string(key), "") << key;
  }
  json j = fencedPaper();
  j["geofence"]["polygons"][0]["inclusion"] = "yes";
  j["geofence"]["circles"][0]["colour"] = "red";
  const auto r = parseScenario(j);
  EXPECT_ISSUE(r.issues, "/geofence/polygons/0/inclusion", "true or false");
  EXPECT_ISSUE(r.issues, "/geofence/circles/0/colour", "");
}

TEST(FenceBlocksReader, HomeMustBeInsideInclusionAndOutsideExclusionZones) {
  json j = fencedPaper();
  j["geofence"]["circles"][0] = json::parse(R"({"inclusion": false, "x_m": 100, "y_m": 0, "radius_m": 300})");
  j["geofence"]["polygons"][1]["points"] =
      json::parse(R"([{"x_m": 1000, "y_m": 1000}, {"x_m": 2000, "y_m": 1000}, {"x_m": 2000, "y_m": 2000}])");
  const auto r = parseScenario(j);
  EXPECT_ISSUE(r.issues, "/geofence/circles/0", "inside this exclusion zone");
  EXPECT_ISSUE(r.issues, "/geofence/polygons/1", "outside this inclusion zone");
}

TEST(FenceBlocksReader, RallyIdsDifferFromWaypointsAndEachOther) {
  json j = fencedPaper();
  j["rally_points"][0]["id"] = 4;
  j["rally_points"].push_back(json::parse(R"({"id": 102, "x_m": 0, "y_m": 0, "z_m": 0})"));
  j["rally_points"][1]["x_m"] = 2e6;
  const auto r = parseScenario(j);
  EXPECT_ISSUE(r.issues, "/rally_points/0/id", "waypoint's");
  EXPECT_ISSUE(r.issues, "/rally_points/2/id", "duplicate id 102 (also /rally_points/1)");
  EXPECT_ISSUE(r.issues, "/rally_points/1/x_m", "");
}

}  // namespace
}  // namespace pdm
