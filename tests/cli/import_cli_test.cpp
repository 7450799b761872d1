// SPDX-License-Identifier: GPL-3.0-or-later
// `pdm import` end to end (docs/formats.md): export -> import round trips within 1 mm that
// `pdm validate` accepts, --reward and --vehicle, errors naming the line or key of broken files with exit
// code 2, and the same scenario under LC_ALL=de_DE.UTF-8.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_temp_dir.h"
#include "io/scenario_io.h"
#include "run_pdm.h"

namespace pdm {
namespace {

using test::CliTempDir;
using test::readWholeFile;
using test::runPdm;

const std::string kPaper10Path = std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp.json";
const std::string kImportPaper10 = "\"" + kPaper10Path + "\"";

Scenario loadOrFail(const std::filesystem::path& p) {
  ScenarioLoadResult r = loadScenarioFile(p);
  EXPECT_TRUE(r.ok()) << p << ": " << (r.issues.empty() ? std::string("?") : r.issues.front().toString());
  return r.ok() ? *r.scenario : Scenario{};
}

void expectRoundTrip(const std::string& ext, const std::string& env = "") {
  CliTempDir dir("import_round_trip");
  auto r = runPdm("export " + kImportPaper10 + " --route 4,5,8,1 -o " + dir.quoted("route." + ext), env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runPdm("import " + dir.quoted("route." + ext) + " -o " + dir.quoted("imported.json"), env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 waypoints"), std::string::npos) << r.out;
  const auto v = runPdm("validate " + dir.quoted("imported.json"));
  EXPECT_EQ(v.exit_code, 0) << v.err;

  const Scenario original = loadOrFail(kPaper10Path);
  const Scenario imported = loadOrFail(dir / "imported.json");
  EXPECT_EQ(imported.home, original.home);
  ASSERT_EQ(imported.waypoints.size(), 4u);
  EXPECT_EQ(imported.initial_route, (std::vector<int>{1, 2, 3, 4, 1}));
  EXPECT_TRUE(imported.faults.empty());
  const int from[] = {4, 5, 8};
  for (int i = 0; i < 3; ++i) {
    const Waypoint& a = *original.findWaypoint(from[i]);
    const Waypoint& b = *imported.findWaypoint(i + 2);
    EXPECT_NEAR(b.x_m, a.x_m, 1e-3) << ext << ": waypoint " << a.id;
    EXPECT_NEAR(b.y_m, a.y_m, 1e-3) << ext << ": waypoint " << a.id;
    EXPECT_NEAR(b.z_m, a.z_m, 1e-3) << ext << ": waypoint " << a.id;
    EXPECT_EQ(b.reward, 10.0) << "the default reward";
  }
}

TEST(ImportCli, PlanRoundTripWithinAMillimetre) {
  expectRoundTrip("plan");
}
TEST(ImportCli, WaypointsRoundTripWithinAMillimetre) {
  expectRoundTrip("waypoints");
}
TEST(ImportCli, RoundTripUnderAGermanLocale) {
  expectRoundTrip("waypoints", "LC_ALL=de_DE.UTF-8");
}

TEST(ImportCli, SkippedItemsAreNotedOnStderr) {
  CliTempDir dir("import_notes");
  ASSERT_EQ(runPdm("export " + kImportPaper10 + " --route 8,1 --land -o " + dir.quoted("r.plan")).exit_code, 0);
  // Items: DO_CHANGE_SPEED, waypoint 8, land.
  const auto r = runPdm("import " + dir.quoted("r.plan") + " -o " + dir.quoted("s.json"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: /mission/items/2: land (command 21) skipped"), std::string::npos) << r.err;
}

TEST(ImportCli, RewardVehicleAndName) {
  CliTempDir dir("import_options");
  ASSERT_EQ(runPdm("export " + kImportPaper10 + " --route 4,8,1 -o " + dir.quoted("r.waypoints")).exit_code, 0);
  auto r = runPdm("import " + dir.quoted("r.waypoints") + " -o " + dir.quoted("s.json") +
                  " --reward 3.5 --vehicle edge540 --name \"Ridge survey\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Scenario s = loadOrFail(dir / "s.json");
  EXPECT_EQ(s.name, "Ridge survey");
  EXPECT_EQ(s.vehicle_ref, "edge540");
  EXPECT_EQ(s.waypoints[1].reward, 3.5);
  EXPECT_EQ(s.waypoints[0].reward, 0.0) << "home";

  r = runPdm("import " + dir.quoted("r.waypoints") + " -o " + dir.quoted("t.json") + " --vehicle cessna172");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown vehicle 'cessna172' (bundled vehicles: edge540"), std::string::npos) << r.err;
  r = runPdm("import " + dir.quoted("r.waypoints") + " -o " + dir.quoted("t.json") + " --reward -1");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "t.json"));
}

TEST(ImportCli, BrokenFilesExitTwoNamingTheLineOrKey) {
  CliTempDir dir("import_broken");
  struct Case {
    std::string file, text, message;
  };
  const std::string home = "0\t1\t0\t16\t0\t0\t0\t0\t37.086\t-76.381\t3\t1\n";
  const Case cases[] = {
      {"eleven.waypoints", "QGC WPL 110\n" + home + "1\t0\t3\t16\t0\t0\t0\t0\t37.09\t-76.38\t100\n",
       "eleven.waypoints: line 3: must have 12 TAB-separated fields"},
      {"text.waypoints", "QGC WPL 110\n" + home + "1\t0\t3\t16\t0\t0\t0\t0\tnorth\t-76.38\t100\t1\n",
       "line 3: field 9 (lat) must be a number (found \"north\")"},
      {"old.waypoints", "QGC WPL 120\n" + home, "line 1: the first line must be \"QGC WPL 110\""},
      {"notjson.plan", "QGC WPL 110\n", "notjson.plan: parse error"},
      {"scenario.plan", readWholeFile(kPaper10Path), "/fileType: must be \"Plan\" (found \"pdm-scenario\")"},
      {"noitems.plan", R"({"fileType": "Plan", "version": 1, "mission": {"version": 2,
         "plannedHomePosition": [37.086, -76.381, 3]}})",
       "/mission/items: required key missing"},
      {"route.kml", "<kml/>", "expected .plan (QGroundControl) or .waypoints"},
  };
  for (const Case& c : cases) {
    std::ofstream(dir / c.file, std::ios::binary) << c.text;
    const auto r = runPdm("import " + dir.quoted(c.file) + " -o " + dir.quoted("s.json"));
    EXPECT_EQ(r.exit_code, 2) << c.file << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.file << "\n" << r.err;
    EXPECT_EQ(r.out, "") << c.file;
    EXPECT_FALSE(std::filesystem::exists(dir / "s.json")) << c.file;
  }
}

TEST(ImportCli, UnwritableOutputExitsTwo) {
  CliTempDir dir("import_unwritable");
  ASSERT_EQ(runPdm("export " + kImportPaper10 + " --route 8,1 -o " + dir.quoted("r.plan")).exit_code, 0);
  const auto r = runPdm("import " + dir.quoted("r.plan") + " -o " + dir.quoted("no/such/dir/s.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("pdm import: -o: "), std::string::npos) << r.err;
}

TEST(ImportCli, MissingOutputIsBadUsage) {
  const auto r = runPdm("import mission.plan");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--output"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pdm
