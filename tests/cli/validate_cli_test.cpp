// SPDX-License-Identifier: GPL-3.0-or-later
// `pdm validate` end to end: exit codes, the success line on stdout, every problem on stderr.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "io/vehicle_io.h"
#include "model/atmosphere.h"
#include "run_pdm.h"

namespace pdm {
namespace {

using test::runPdm;

const std::string kValidateScenarios = std::string(PDM_SOURCE_DIR) + "/scenarios/";
const std::string kValidateData = std::string(PDM_TEST_DATA_DIR) + "/io/";

std::string oneDecimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

TEST(ValidateCli, ValidScenarioPrintsASummaryAndExitsZero) {
  const std::string path = kValidateScenarios + "paper-10wp.json";
  const auto r = runPdm("validate \"" + path + "\"");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, path + ": valid (10 waypoints, vehicle edge540)\n");
  EXPECT_EQ(r.err, "");
}

TEST(ValidateCli, EveryBundledPaperScenarioIsValid) {
  for (const char* name : {"paper-07wp.json", "paper-08wp.json", "paper-09wp.json"}) {
    const auto r = runPdm("validate \"" + kValidateScenarios + name + "\"");
    EXPECT_EQ(r.exit_code, 0) << name << r.err;
    EXPECT_NE(r.out.find("valid (" + std::string(name).substr(7, 1) + " waypoints"), std::string::npos)
        << r.out;
  }
}

TEST(ValidateCli, VehicleByPathIsResolvedFromTheScenarioDirectory) {
  const auto r = runPdm("validate \"" + kValidateData + "vehicle_by_path.json\"");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("valid (7 waypoints, vehicle test-uav)"), std::string::npos) << r.out;
}

TEST(ValidateCli, InvalidScenarioListsEveryProblemAndExitsTwo) {
  const auto r = runPdm("validate \"" + kValidateData + "invalid_scenario.json\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  // The fixture's vehicle is a snapshot (tests/data/io/vehicles/test_uav.json), so this number is fixed by
  // it.
  const auto v = *loadVehicleFile(kValidateData + "vehicles/test_uav.json").vehicle;
  const double rho = isaAtmosphere(3.0 + 450.0).density_kgpm3;
  const double stall = std::sqrt(2 * v.mass_kg * kGravity_mps2 / (rho * v.wing_area_m2 * v.cl_max));
  const std::string expected =
      "/waypoints/1/airspeed_mps: must be > stall speed " + oneDecimal(stall) +
      "\n"
      "/waypoints/2/bank_deg: must be in (0, 60]\n"
      "/waypoints/4/reward: must be >= 0\n"
      "/faults/0/onset/leg: 3 -> 2 is not a leg of initial_route (a consecutive pair of it)\n"
      "/simulation/dt_s: must be in (0, 60]\n"
      "/colour: unknown key (only keys starting with \"x-\" may be added)\n";
  EXPECT_EQ(r.err, expected);
}

// A value the loader accepts but the aircraft cannot fly: a warning on stderr under the value's JSON path,
// and still exit 0 with the summary (docs/formats.md, "Plausibility warnings").
TEST(ValidateCli, AWaypointOutOfReachWarnsAndStillExitsZero) {
  auto j = nlohmann::json::parse(test::readWholeFile(kValidateScenarios + "paper-10wp.json"));
  j["waypoints"][3]["z_m"] = 15000.0;
  j["waypoints"][3]["airspeed_mps"] = 45.0;  // above the stall speed of the thin air there
  const auto dir =
      std::filesystem::temp_directory_path() / ("pdm_validate_warn_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "high.json").string();
  std::ofstream(path) << j.dump(2);
  const auto r = runPdm("validate \"" + path + "\"");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, path + ": valid (10 waypoints, vehicle edge540)\n");
  EXPECT_EQ(r.err.rfind("/waypoints/3/z_m: warning: the climb to 15000 m above home", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  // At 30 m/s the air there is too thin for level flight: an error, as docs/formats.md says.
  j["waypoints"][3]["airspeed_mps"] = 30.0;
  std::ofstream(path) << j.dump(2);
  const auto refused = runPdm("validate \"" + path + "\"");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("/waypoints/3/airspeed_mps: must be > stall speed"), std::string::npos)
      << refused.err;
  std::filesystem::remove_all(dir);
}

TEST(ValidateCli, NewerVersionSaysSo) {
  const auto r = runPdm("validate \"" + kValidateData + "newer_version.json\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "/version: version 2 is newer than this program supports (1)\n");
}

TEST(ValidateCli, UnknownVehicleListsTheBundledOnes) {
  const auto r = runPdm("validate \"" + kValidateData + "unknown_vehicle.json\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/vehicle: unknown vehicle \"cessna172\" (bundled vehicles: edge540"),
            std::string::npos)
      << r.err;
}

TEST(ValidateCli, UnreadableOrNonJsonFilesExitTwoNamingTheFile) {
  const std::string missing = kValidateData + "missing.json";
  auto r = runPdm("validate \"" + missing + "\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind(missing + ": cannot read", 0), 0u) << r.err;
  const std::string text = kValidateData + "not_json.txt";
  r = runPdm("validate \"" + text + "\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind(text + ": parse error at byte 1 (line 1, column 2)", 0), 0u) << r.err;
  r = runPdm("validate \"" + kValidateData + "\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
}

TEST(ValidateCli, MissingArgumentIsBadUsage) {
  const auto r = runPdm("validate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("SCENARIO"), std::string::npos) << r.err;
}

TEST(ValidateCli, HelpExplainsOutputAndExitCodes) {
  const auto r = runPdm("validate --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("SCENARIO"), std::string::npos);
  EXPECT_NE(r.out.find("JSON pointer"), std::string::npos);
  EXPECT_NE(r.out.find("exits 0"), std::string::npos);
  EXPECT_NE(r.out.find("exits 2"), std::string::npos);
}

}  // namespace
}  // namespace pdm
