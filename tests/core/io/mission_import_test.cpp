// SPDX-License-Identifier: GPL-3.0-or-later
// A scenario from a mission file, shared by `pdm import` and the station: a good file gives a scenario that
// the loader accepts, a broken file names its line, and an unknown vehicle is refused.
#include "io/mission_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/route_export.h"
#include "route_export_test_support.h"

namespace pdm {
namespace {

std::filesystem::path writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("pdm_mission_import_" + name);
  std::ofstream(path) << text;
  return path;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

TEST(MissionImport, AGoodFileGivesAScenarioNamedAfterIt) {
  const auto path = writeFile("good.plan", writeQgcPlan(test::exportOf(RouteFormat::QgcPlan)));
  const MissionImportResult r = importMissionFile(path, {});
  ASSERT_TRUE(r.ok()) << joined(r.problems());
  EXPECT_TRUE(r.problems().empty());
  EXPECT_EQ(r.scenario->name, "Imported from pdm_mission_import_good.plan");
  EXPECT_EQ(r.scenario->waypoints.size(), r.file.waypoints.size() + 1);
  EXPECT_EQ(r.scenario->vehicle_ref, "edge540");
  std::filesystem::remove(path);
}

TEST(MissionImport, ABrokenFileNamesItsLine) {
  const auto path = writeFile("broken.waypoints",
                              "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t37.1\t-76.3\t3\t1\n"
                              "1\t0\t3\t16\t0\t0\t0\t0\tnorth\t-76.3\t100\t1\n");
  const MissionImportResult r = importMissionFile(path, {});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(joined(r.problems()).find("line 3"), std::string::npos) << joined(r.problems());
  std::filesystem::remove(path);
}

TEST(MissionImport, AnUnknownVehicleIsRefused) {
  const auto path = writeFile("vehicle.plan", writeQgcPlan(test::exportOf(RouteFormat::QgcPlan)));
  MissionImportOptions options;
  options.vehicle = "cessna172";
  const MissionImportResult r = importMissionFile(path, options);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.vehicle_problem.find("unknown vehicle 'cessna172' (bundled vehicles: edge540"),
            std::string::npos);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace pdm
