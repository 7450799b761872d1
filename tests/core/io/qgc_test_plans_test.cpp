// SPDX-License-Identifier: GPL-3.0-or-later
// QGroundControl's own fixed-wing test plans (tests/data/qgc, README there): a loiter-turns item whose
// altitude is only in "Altitude" (params[6] null, AltitudeMode 3), a terrain-frame waypoint, a
// loiter-to-altitude item and a DO_CHANGE_SPEED to a ground speed. They import whole, each oddity with a note
// naming its item, and are refused with --strict where terrain data would be needed.
#include <gtest/gtest.h>

#include "io/mission_import.h"
#include "io_test_support.h"

namespace pdm {
namespace {

using test::describe;

const std::string kQgcDir = std::string(PDM_TEST_DATA_DIR) + "/qgc/";

TEST(QgcTestPlans, ArduPlaneSitlPlanImportsWithANoteForEachOddItem) {
  const RouteImportResult r = importRouteFile(kQgcDir + "ArduPilotSITL-ArduPlane.plan");
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  // Items 2, 3 (AMSL 784 over a home at 584: 200 m), 4 (loiter, "Altitude" 150 above terrain), 5 (terrain
  // frame, 100), 6 (loiter to altitude, 80), 8 and 9.
  ASSERT_EQ(r.waypoints.size(), 7u);
  const double expected_z[] = {120, 200, 150, 100, 80, 60, 40};
  for (std::size_t i = 0; i < 7; ++i) EXPECT_NEAR(r.waypoints[i].position.z_m, expected_z[i], 1e-6) << i;
  EXPECT_ISSUE(r.notes, "/mission/items/0", "take-off");
  EXPECT_ISSUE(r.notes, "/mission/items/3", "AltitudeMode 3 (above terrain)");
  EXPECT_ISSUE(r.notes, "/mission/items/3", "loiter (command 18)");
  EXPECT_ISSUE(r.notes, "/mission/items/4", "frame 10 (above terrain)");
  EXPECT_ISSUE(r.notes, "/mission/items/5", "loiter (command 31)");
  EXPECT_ISSUE(r.notes, "/mission/items/6", "ground speed of 18 m/s");
  EXPECT_ISSUE(r.notes, "/mission/items/9", "land");
  // The DO_CHANGE_SPEED (item 6) sets the airspeed of the waypoints after it only.
  EXPECT_FALSE(r.waypoints[4].airspeed_mps);
  ASSERT_TRUE(r.waypoints[5].airspeed_mps);
  EXPECT_EQ(*r.waypoints[5].airspeed_mps, 18.0);
  EXPECT_EQ(r.waypoints[6].airspeed_source, "/mission/items/6");
}

TEST(QgcTestPlans, StrictRefusesTheItemsThatNeedTerrainData) {
  const RouteImportResult r = importRouteFile(kQgcDir + "TerrainTest-ArduPlane.plan", {true});
  EXPECT_FALSE(r.ok());
  EXPECT_ISSUE(r.issues, "/mission/items/3", "terrain");
  EXPECT_ISSUE(r.issues, "/mission/items/4", "terrain");
}

TEST(QgcTestPlans, BothPlansBecomeScenariosThatLoad) {
  for (const char* name : {"ArduPilotSITL-ArduPlane.plan", "TerrainTest-ArduPlane.plan"}) {
    const MissionImportResult m = importMissionFile(kQgcDir + name, {});
    ASSERT_TRUE(m.ok()) << name << ": " << (m.problems().empty() ? "" : m.problems().front());
    ASSERT_EQ(m.scenario->waypoints.size(), 8u) << name;
    // The Edge 540 flies 18 m/s above its stall speed at these heights: the last two waypoints take it.
    const double def = m.scenario->vehicle.default_airspeed_mps;
    for (std::size_t i = 0; i < 8; ++i)
      EXPECT_EQ(m.scenario->waypoints[i].airspeed_mps, i >= 6 ? 18.0 : def) << name << " " << i;
  }
  // A speed the vehicle cannot fly keeps the default, with a note naming the item.
  const std::string text = test::fileText(kQgcDir + "TerrainTest-ArduPlane.plan");
  nlohmann::json j = nlohmann::json::parse(text);
  j["mission"]["items"][6]["params"][1] = 9.0;
  const RouteImportResult r = parsePlanText(j.dump());
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  ScenarioFromImportOptions o;
  o.vehicle = *bundledVehicle("edge540");
  std::vector<LoadIssue> notes;
  const Scenario slow = scenarioFromImport(r, o, &notes);
  EXPECT_ISSUE(notes, "/mission/items/6", "keeps the default");
  EXPECT_EQ(slow.waypoints.back().airspeed_mps, o.vehicle.default_airspeed_mps);
  MissionImportOptions strict;
  strict.strict = true;
  EXPECT_FALSE(importMissionFile(kQgcDir + "ArduPilotSITL-ArduPlane.plan", strict).ok());
}

}  // namespace
}  // namespace pdm
