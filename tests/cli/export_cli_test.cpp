// SPDX-License-Identifier: GPL-3.0-or-later
// `pdm export` and `pdm plan --export` end to end (docs/formats.md): every format by extension or
// flag, --land and --firmware, the CSV predictions, a failing route written with a warning, exit code 2 for
// every kind of bad input, and byte-identical output under LC_ALL=de_DE.UTF-8.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_temp_dir.h"
#include "run_pdm.h"

namespace pdm {
namespace {

using test::CliTempDir;
using test::readWholeFile;
using test::runPdm;

const std::string kExportPaper10 = "\"" + std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp.json\"";
const std::string kPaper07 = "\"" + std::string(PDM_SOURCE_DIR) + "/scenarios/paper-07wp.json\"";

// paper-10wp with waypoint 9 moved 800 km east: a battery or motor limit ends any flight to it.
std::string writeFailingScenario(const CliTempDir& dir) {
  auto j = nlohmann::json::parse(readWholeFile(std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp.json"));
  for (auto& w : j["waypoints"])
    if (w["id"] == 9) w["x_m"] = 800000;
  std::ofstream(dir / "far.json") << j.dump(2);
  return dir.quoted("far.json");
}

TEST(ExportCli, WritesEveryFormatChosenByTheExtension) {
  CliTempDir dir("export_formats");
  for (const std::string ext : {"plan", "waypoints", "kml", "geojson", "csv"}) {
    const auto r = runPdm("export " + kExportPaper10 + " --route 8,1 -o " + dir.quoted("r." + ext));
    ASSERT_EQ(r.exit_code, 0) << ext << ": " << r.err;
    EXPECT_NE(r.out.find("wrote "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(" + ext + ": route 8,1"), std::string::npos) << r.out;
  }
  const auto plan = nlohmann::json::parse(readWholeFile(dir / "r.plan"));
  EXPECT_EQ(plan["fileType"], "Plan");
  // DO_CHANGE_SPEED to waypoint 8's 30 m/s (the first leg always sets it), waypoint 8, RTL; home's
  // airspeed is 8's, so no second change.
  ASSERT_EQ(plan["mission"]["items"].size(), 3u);
  EXPECT_EQ(plan["mission"]["items"][0]["command"], 178);
  EXPECT_EQ(plan["mission"]["items"][1]["command"], 16);
  EXPECT_EQ(readWholeFile(dir / "r.waypoints").rfind("QGC WPL 110\n0\t1\t0\t16\t", 0), 0u);
  EXPECT_NE(readWholeFile(dir / "r.kml").find("<altitudeMode>absolute</altitudeMode>"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(readWholeFile(dir / "r.geojson"))["type"], "FeatureCollection");
  EXPECT_EQ(readWholeFile(dir / "r.csv").rfind("id,name,x_m,y_m,z_m,lat_deg,lon_deg,alt_rel_m,", 0), 0u);
}

TEST(ExportCli, FormatFlagLandAndFirmware) {
  CliTempDir dir("export_flags");
  auto r = runPdm("export " + kExportPaper10 + " --route 8,1 --format plan --land --firmware px4 -o " +
                  dir.quoted("r.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = nlohmann::json::parse(readWholeFile(dir / "r.txt"));
  EXPECT_EQ(plan["mission"]["firmwareType"], 12);
  EXPECT_EQ(plan["mission"]["items"].back()["command"], 21);
  r = runPdm("export " + kExportPaper10 + " --route 8,1 -o " + dir.quoted("d.plan"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto defaults = nlohmann::json::parse(readWholeFile(dir / "d.plan"));
  EXPECT_EQ(defaults["mission"]["firmwareType"], 3);
  EXPECT_EQ(defaults["mission"]["items"].back()["command"], 20);
}

TEST(ExportCli, CsvCarriesThePredictedArrivalAtHome) {
  CliTempDir dir("export_csv");
  const auto r = runPdm("export " + kExportPaper10 + " --route 1 -o " + dir.quoted("home.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "") << "flying straight home after the fault is feasible";
  const std::string csv = readWholeFile(dir / "home.csv");
  const auto nl = csv.find('\n');
  const std::string row = csv.substr(nl + 1, csv.find('\n', nl + 1) - nl - 1);
  EXPECT_EQ(row.rfind("1,Home,0,0,0,37.08600000,-76.38100000,0,", 0), 0u) << row;
  EXPECT_NE(row.substr(row.size() - 3), ",,,")
      << "arrival time, SoC and motor temperature are predicted: " << row;
}

TEST(ExportCli, RoutePredictedToFailIsWrittenWithAWarning) {
  CliTempDir dir("export_failing");
  const std::string scenario = writeFailingScenario(dir);
  const auto r = runPdm("export " + scenario + " --route 9,1 -o " + dir.quoted("far.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: the simulator predicts route 9,1 to fail"), std::string::npos) << r.err;
  const std::string csv = readWholeFile(dir / "far.csv");
  EXPECT_NE(csv.find("\n9,,800000,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",,,\n1,Home,"), std::string::npos) << "waypoint 9 is never reached: " << csv;
}

TEST(ExportCli, BadInputExitsTwoWithAMessageAndWritesNothing) {
  CliTempDir dir("export_bad");
  const std::string out = " -o " + dir.quoted("r.plan");
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"export " + kExportPaper10 + " --route 8,1 --format shp" + out, "unknown format 'shp'"},
      {"export " + kExportPaper10 + " --route 8,1 -o " + dir.quoted("r.txt"), "cannot tell the format"},
      {"export " + kExportPaper10 + " --route 8,1 -o " + dir.quoted("no/such/dir/r.plan"), "cannot create a file"},
      {"export " + kExportPaper10 + " --route 8,3" + out, "must end at home"},
      {"export " + kExportPaper10 + " --route 8,x,1" + out, "route item 'x'"},
      {"export " + kExportPaper10 + " --route 8,42,1" + out, "waypoint 42"},
      {"export " + kExportPaper10 + " --route 8,1 --firmware inav" + out, "unknown firmware"},
      {"export \"" + std::string(PDM_TEST_DATA_DIR) + "/io/invalid_scenario.json\" --route 2,1" + out,
       "must be"},
      {"export " + kExportPaper10 + out, "--route"},
  };
  for (const Case& c : cases) {
    const auto r = runPdm(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "r.plan")) << c.args;
    EXPECT_FALSE(std::filesystem::exists(dir / "r.txt")) << c.args;
  }
}

TEST(ExportCli, GermanLocaleGivesTheSameBytes) {
  CliTempDir dir("export_locale");
  for (const std::string ext : {"waypoints", "csv", "kml", "plan", "geojson"}) {
    const auto c = runPdm("export " + kExportPaper10 + " --route 4,8,1 -o " + dir.quoted("c." + ext));
    const auto de =
        runPdm("export " + kExportPaper10 + " --route 4,8,1 -o " + dir.quoted("de." + ext), "LC_ALL=de_DE.UTF-8");
    ASSERT_EQ(c.exit_code, 0) << c.err;
    ASSERT_EQ(de.exit_code, 0) << de.err;
    EXPECT_EQ(readWholeFile(dir / ("de." + ext)), readWholeFile(dir / ("c." + ext))) << ext;
  }
  EXPECT_NE(readWholeFile(dir / "de.waypoints").find("\t37.08600000\t-76.38100000\t3.000000\t1\n"),
            std::string::npos);
  EXPECT_EQ(readWholeFile(dir / "de.waypoints").find(','), std::string::npos);
}

TEST(PlanCli, ExportWritesTheBestRoute) {
  CliTempDir dir("plan_export");
  const auto r = runPdm("plan " + kPaper07 + " --planner bt --json --export " + dir.quoted("best.plan"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // stdout still holds exactly one JSON object
  const auto route = j["route"].get<std::vector<int>>();
  ASSERT_FALSE(route.empty());
  const auto plan = nlohmann::json::parse(readWholeFile(dir / "best.plan"));
  const auto& items = plan["mission"]["items"];
  // One waypoint item per id of the route but the final home, each leg at a new airspeed after a
  // DO_CHANGE_SPEED (docs/formats.md, "Ground-station files"), then RTL.
  std::size_t waypoints = 0, speeds = 0;
  for (const auto& it : items) {
    waypoints += it["command"] == 16 ? 1 : 0;
    speeds += it["command"] == 178 ? 1 : 0;
  }
  EXPECT_EQ(waypoints + 1, route.size());
  EXPECT_GE(speeds, 1u);
  EXPECT_EQ(waypoints + speeds + 1, items.size());
  EXPECT_EQ(items.back()["command"], 20);
  EXPECT_NE(r.err.find("wrote "), std::string::npos) << r.err;
}

TEST(PlanCli, ExportWithAnUnknownExtensionFailsBeforePlanning) {
  CliTempDir dir("plan_export_bad");
  const auto r = runPdm("plan " + kPaper07 + " --planner bt --export " + dir.quoted("best.docx"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot tell the format"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "") << "nothing planned";
}

}  // namespace
}  // namespace pdm
