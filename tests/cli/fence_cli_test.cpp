// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end: geofences and rally points on the command line (docs/formats.md, "Geofences and rally
// points"): `simulate --route 4,8,101` lands at the rally point, `plan` of the severe fault lands at the
// field, a hand route through a no-fly zone is flown around it, `validate` warns and refuses, `import` takes
// QGroundControl's test plans whole (refused with --strict), `export` ends at the rally point, `fly` and
// `campaign` record a landing at a field as outcome "rally", and the exported airspeeds import back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_temp_dir.h"
#include "run_pdm.h"

namespace pdm::test {
namespace {

const std::string kFenceScenarios = std::string(PDM_SOURCE_DIR) + "/scenarios/";
const std::string kFenced = kFenceScenarios + "paper-10wp-fenced.json";
const std::string kSevere = kFenceScenarios + "paper-10wp-severe-field.json";
const std::string kQgc = std::string(PDM_TEST_DATA_DIR) + "/qgc/";
// Motor 2 fails on a long level leg 6.75 km out, the survivor at 0.1: no route gets home, Field B 600 m away.
const std::string kRallyLoop = std::string(PDM_TEST_DATA_DIR) + "/loop/rally-field.json";

TEST(FenceCli, SimulateARouteEndingAtARallyPointLandsThere) {
  const PdmRun r = runPdm("simulate \"" + kFenced + "\" --route 4,8,101 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["visited"].back(), 101);
  // Home's 41 is not earned: 52 (waypoint 2) + 71 (4) + 95 (8).
  EXPECT_DOUBLE_EQ(j["reward"].get<double>(), 52.0 + 71.0 + 95.0);
  ASSERT_TRUE(j.contains("rally_points_of_no_return"));
  EXPECT_EQ(j["rally_points_of_no_return"][0]["id"], 101);
  EXPECT_NE(runPdm("simulate \"" + kFenced + "\" --route 101,4,1").exit_code, 0);
}

TEST(FenceCli, TheSevereFaultIsPlannedToTheField) {
  const PdmRun r = runPdm("plan \"" + kSevere + "\" --planner exact --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "optimal");
  EXPECT_EQ(j["route"].back(), 101);
  // Without the field no route lands safely.
  nlohmann::json s = nlohmann::json::parse(readWholeFile(kSevere));
  s.erase("rally_points");
  const CliTempDir dir("fence_cli");
  const auto path = dir / "severe.json";
  std::ofstream(path) << s.dump();
  EXPECT_EQ(runPdm("plan \"" + path.string() + "\" --planner exact --json").exit_code, 1);
}

TEST(FenceCli, AHandRouteThroughANoFlyZoneIsFlownAroundItAndTheExportHasTheDetour) {
  // 4 -> 8 passes the no-fly circle at (2800, 370) of paper-10wp-fenced.
  const PdmRun r = runPdm("simulate \"" + kFenced + "\" --route 4,8,1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CliTempDir dir("fence_cli_export");
  const auto plan = dir / "route.plan";
  const PdmRun e = runPdm("export \"" + kFenced + "\" --route 4,8,1 -o \"" + plan.string() + "\"");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto j = nlohmann::json::parse(readWholeFile(plan));
  int waypoints = 0;
  for (const auto& it : j["mission"]["items"]) waypoints += it["command"] == 16 ? 1 : 0;
  EXPECT_GT(waypoints, 2) << "4 and 8 and at least one detour point";
  EXPECT_EQ(j["geoFence"]["circles"].size(), 1u);
  EXPECT_EQ(j["rallyPoints"]["points"].size(), 1u);
  const PdmRun rally = runPdm("export \"" + kFenced + "\" --route 4,8,101 -o \"" + plan.string() + "\"");
  ASSERT_EQ(rally.exit_code, 0) << rally.err;
  EXPECT_EQ(nlohmann::json::parse(readWholeFile(plan))["mission"]["items"].back()["command"], 21);
}

TEST(FenceCli, ValidateWarnsAboutWaypointsInZonesAndRefusesHomeInOne) {
  nlohmann::json s = nlohmann::json::parse(readWholeFile(kFenced));
  s["geofence"]["circles"].push_back({{"inclusion", false}, {"x_m", 3800}, {"y_m", 1440}, {"radius_m", 200}});
  const CliTempDir dir("fence_cli_validate");
  const auto path = dir / "warn.json";
  std::ofstream(path) << s.dump();
  const PdmRun warn = runPdm("validate \"" + path.string() + "\"");
  EXPECT_EQ(warn.exit_code, 0) << warn.err;
  EXPECT_NE(warn.err.find("/waypoints/3: warning:"), std::string::npos) << warn.err;
  EXPECT_NE(warn.err.find("/geofence/circles/1"), std::string::npos) << warn.err;
  s["geofence"]["circles"].push_back({{"inclusion", false}, {"x_m", 100}, {"y_m", 0}, {"radius_m", 200}});
  std::ofstream(path) << s.dump();
  const PdmRun refuse = runPdm("validate \"" + path.string() + "\"");
  EXPECT_EQ(refuse.exit_code, 2);
  EXPECT_NE(refuse.err.find("/geofence/circles/2"), std::string::npos) << refuse.err;
  // A rally point in a no-fly zone is refused as home there is, naming the point and the zone.
  s["geofence"]["circles"].erase(2);
  s["rally_points"][0]["x_m"] = 2800;
  s["rally_points"][0]["y_m"] = 370;
  std::ofstream(path) << s.dump();
  const PdmRun rally = runPdm("validate \"" + path.string() + "\"");
  EXPECT_EQ(rally.exit_code, 2);
  EXPECT_NE(
      rally.err.find("/rally_points/0: rally point 101 lies inside the exclusion zone /geofence/circles/0"),
      std::string::npos)
      << rally.err;
}

TEST(FenceCli, QgroundcontrolsFixedWingTestPlansImportWholeUnlessStrict) {
  const CliTempDir dir("fence_cli_import");
  for (const char* name : {"ArduPilotSITL-ArduPlane.plan", "TerrainTest-ArduPlane.plan"}) {
    const auto out = dir / (std::string(name) + ".json");
    const PdmRun r = runPdm("import \"" + kQgc + name + "\" -o \"" + out.string() + "\"");
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_NE(r.err.find("note: /mission/items/4"), std::string::npos) << r.err;  // the terrain frame
    EXPECT_EQ(runPdm("validate \"" + out.string() + "\"").exit_code, 0);
    const PdmRun strict = runPdm("import \"" + kQgc + name + "\" --strict -o \"" + out.string() + "\"");
    EXPECT_EQ(strict.exit_code, 2) << name;
    EXPECT_NE(strict.err.find("terrain"), std::string::npos) << strict.err;
  }
}

TEST(FenceCli, FlyAndCampaignRecordALandingAtAFieldAsItsOwnOutcome) {
  nlohmann::json without = nlohmann::json::parse(readWholeFile(kRallyLoop));
  without.erase("rally_points");
  const CliTempDir dir("fence_cli_loop");
  std::ofstream(dir / "no-field.json") << without.dump();
  EXPECT_EQ(runPdm("plan " + dir.quoted("no-field.json") + " --planner exact").exit_code, 1)
      << "home out of reach";

  const PdmRun fly = runPdm("fly \"" + kRallyLoop + "\" --seed 1 --json");
  ASSERT_EQ(fly.exit_code, 0) << "a rally landing is safe: " << fly.err;
  const auto j = nlohmann::json::parse(fly.out);
  EXPECT_EQ(j["outcome"], "rally");
  EXPECT_EQ(j["visited"].back(), 101);
  // The fault's replanning heads for the field, and every later one keeps it. The later ones are the
  // deviation trigger's: with no uncertainty block the band is a fraction of a degree wide, and it leaves out
  // the latency's 2 s at 160 A on the old leg, so the surviving motor runs 2 C above it
  // (docs/mission_loop.md, "DX", on the belief's efficiency).
  ASSERT_GE(j["replans"].size(), 1u);
  EXPECT_EQ(j["replans"][0]["reason"], "fault_detected");
  for (const auto& r : j["replans"]) EXPECT_EQ(r["route"], nlohmann::json::array({101}));
  // Waypoint 2's 50 is kept, home's 41 (counted since take-off) is forfeited.
  EXPECT_DOUBLE_EQ(j["reward"].get<double>(), 50.0);

  const PdmRun c =
      runPdm("campaign \"" + kRallyLoop + "\" --runs 2 --seed 1 --out " + dir.quoted("campaign"));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto summary = nlohmann::json::parse(readWholeFile(dir / "campaign" / "summary.json"));
  EXPECT_EQ(summary["rally"], 2);
  EXPECT_EQ(summary["home"], 0);
  EXPECT_EQ(summary["p_home"], 0.0) << "p_home counts home landings only";
  EXPECT_NE(readWholeFile(dir / "campaign" / "runs.csv").find("\n1,rally,50,"), std::string::npos);
}

TEST(FenceCli, ExportedAirspeedsImportBackAsTheWaypointsAirspeeds) {
  // Issue 18, item 6: paper-10's waypoints fly at 25-45 m/s and the exports say so (DO_CHANGE_SPEED).
  const CliTempDir dir("fence_cli_speeds");
  for (const char* ext : {"plan", "waypoints"}) {
    const std::string file = std::string("route.") + ext;
    const PdmRun e =
        runPdm("export \"" + kFenceScenarios + "paper-10wp.json\" --route 4,8,9,7,1 -o " + dir.quoted(file));
    ASSERT_EQ(e.exit_code, 0) << e.err;
    const PdmRun i = runPdm("import " + dir.quoted(file) + " -o " + dir.quoted(file + ".json"));
    ASSERT_EQ(i.exit_code, 0) << i.err;
    const auto s = nlohmann::json::parse(readWholeFile(dir / (file + ".json")));
    std::vector<double> speeds;
    for (const auto& w : s["waypoints"])
      if (w["id"] != 1) speeds.push_back(w["airspeed_mps"].get<double>());
    // Waypoints 4, 8, 9 and 7 of paper-10.
    EXPECT_EQ(speeds, (std::vector<double>{35, 30, 25, 30})) << ext;
  }
}

}  // namespace
}  // namespace pdm::test
