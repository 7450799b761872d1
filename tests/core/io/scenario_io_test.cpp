// SPDX-License-Identifier: GPL-3.0-or-later
// Scenario files as a whole: every bundled one loads, write -> load round trips, atomic save, and hostile
// input (huge, truncated, binary, deeply nested) that must give issues, never a crash.
#include "io/scenario_io.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "io_test_support.h"

namespace pdm {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::describe;

std::vector<fs::path> bundledScenarioFiles() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(test::kSourceDir / "scenarios"))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

Scenario reloaded(const Scenario& s, const fs::path& base_dir = test::kDataDir) {
  const auto r = parseScenarioText(writeScenarioText(s), base_dir);
  EXPECT_TRUE(r.ok()) << describe(r.issues);
  return r.scenario.value_or(Scenario{});
}

class ScratchDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pdm_scenario_io_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(ScenarioIo, EveryBundledScenarioLoads) {
  const auto files = bundledScenarioFiles();
  ASSERT_GE(files.size(), 4u);
  for (const auto& f : files) {
    const auto r = loadScenarioFile(f);
    EXPECT_TRUE(r.ok()) << f << describe(r.issues);
  }
}

TEST(ScenarioIo, PaperScenariosHoldTable1) {
  for (int k : {7, 8, 9, 10}) {
    const std::string name = "paper-" + std::string(k < 10 ? "0" : "") + std::to_string(k) + "wp.json";
    const auto r = loadScenarioFile(test::kSourceDir / "scenarios" / name);
    ASSERT_TRUE(r.ok()) << name << describe(r.issues);
    const Scenario& s = *r.scenario;
    EXPECT_EQ(s.name, "Paper, " + std::to_string(k) + " waypoints");
    ASSERT_EQ(s.waypoints.size(), static_cast<std::size_t>(k));
    for (int i = 0; i < k; ++i) EXPECT_EQ(s.waypoints[i].id, i + 1);
    std::vector<int> route;
    for (int i = 1; i <= k; ++i) route.push_back(i);
    route.push_back(1);
    EXPECT_EQ(s.initial_route, route);
    EXPECT_EQ(s.waypoints[0].name, "Home");
    EXPECT_EQ(s.waypoints[4], (Waypoint{5, "", 500, -1500, 750, 45, 25, 39}));
    EXPECT_EQ(s.waypoints[6], (Waypoint{7, "", 1100, 4000, 400, 30, 20, 33}));
    ASSERT_EQ(s.faults.size(), 1u);
    EXPECT_EQ(s.faults[0], (MotorFault{2, 0.4, 1.0, FaultOnset{FaultOnset::Kind::Leg, 2, 3, 0.325, 0.0}}));
    EXPECT_EQ(s.simulation, (SimulationSettings{SimulationMode::Deterministic, 5, 50, 50, 20, 1}));
    EXPECT_EQ(s.vehicle_ref, "edge540");
  }
  const auto ten = *loadScenarioFile(test::kSourceDir / "scenarios" / "paper-10wp.json").scenario;
  EXPECT_EQ(ten.waypoints[7], (Waypoint{8, "", 1800, -700, 700, 30, 25, 95}));
  EXPECT_EQ(ten.waypoints[9], (Waypoint{10, "", 150, 5200, 600, 40, 15, 30}));
}

TEST(ScenarioIo, RoundTripIsExactForEveryBundledScenario) {
  for (const auto& f : bundledScenarioFiles()) {
    const auto r = loadScenarioFile(f);
    ASSERT_TRUE(r.ok()) << f << describe(r.issues);
    const std::string text = writeScenarioText(*r.scenario);
    const auto back = parseScenarioText(text, f.parent_path());
    ASSERT_TRUE(back.ok()) << f << describe(back.issues);
    EXPECT_EQ(*back.scenario, *r.scenario) << f;
    EXPECT_EQ(writeScenarioText(*back.scenario), text) << f << ": writer output is stable";
  }
}

TEST(ScenarioIo, PaperFilesAreInTheWritersOwnFormat) {
  for (const char* name : {"paper-07wp.json", "paper-08wp.json", "paper-09wp.json", "paper-10wp.json"}) {
    const auto path = test::kSourceDir / "scenarios" / name;
    EXPECT_EQ(writeScenarioText(*loadScenarioFile(path).scenario), test::fileText(path)) << name;
  }
}

TEST(ScenarioIo, WriterKeepsTheKeyOrderOfFormatsMd) {
  const auto s = *loadScenarioFile(test::kSourceDir / "scenarios" / "paper-07wp.json").scenario;
  const auto j = nlohmann::ordered_json::parse(writeScenarioText(s));
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"fileType", "version", "name", "vehicle", "home", "waypoints",
                                            "initial_route", "faults", "simulation", "planning"}));
  std::vector<std::string> wp_keys;
  for (const auto& [k, v] : j["waypoints"][0].items()) wp_keys.push_back(k);
  EXPECT_EQ(wp_keys, (std::vector<std::string>{"id", "name", "x_m", "y_m", "z_m", "airspeed_mps", "bank_deg",
                                               "reward"}));
  EXPECT_FALSE(j["waypoints"][1].contains("name")) << "an empty name is left out";
}

TEST(ScenarioIo, RoundTripWithAnInlineVehicle) {
  Scenario s = *loadScenarioFile(test::kSourceDir / "scenarios" / "paper-08wp.json").scenario;
  s.vehicle_ref.clear();
  s.vehicle.name = "modified";
  s.vehicle.mass_kg = 14.25;
  s.vehicle.parameter_sources["mass_kg"] = "weighed";
  const std::string text = writeScenarioText(s);
  const auto j = json::parse(text);
  ASSERT_TRUE(j["vehicle"].is_object());
  EXPECT_FALSE(j["vehicle"].contains("fileType"));
  EXPECT_EQ(reloaded(s), s);
}

TEST(ScenarioIo, RoundTripWithAVehiclePath) {
  const auto r = loadScenarioFile(test::kDataDir / "vehicle_by_path.json");
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  EXPECT_EQ(r.scenario->vehicle.name, "test-uav");
  EXPECT_EQ(json::parse(writeScenarioText(*r.scenario))["vehicle"], "vehicles/test_uav.json");
  EXPECT_EQ(reloaded(*r.scenario), *r.scenario);
}

TEST(ScenarioIo, RoundTripKeepsEveryFieldExactly) {
  Scenario s = *loadScenarioFile(test::kSourceDir / "scenarios" / "paper-07wp.json").scenario;
  s.name = "Ünïcode \"quoted\"\tname";
  s.home = {-33.8688197, 151.2092955, 58.25};
  s.waypoints[1].x_m = 0.1 + 0.2;
  s.waypoints[1].y_m = -1234.5678901234567;
  s.waypoints[1].z_m = 1e-9;
  s.waypoints[1].reward = 1.0 / 3.0;
  s.waypoints[2].name = "Tower / ~north~";
  s.faults[0].magnitude = 0.3;
  MotorFault timed;
  timed.motor = 1;
  timed.efficiency = 0.55;
  timed.onset.kind = FaultOnset::Kind::Time;
  timed.onset.time_s = 612.5;
  s.faults.push_back(timed);
  s.simulation = {SimulationMode::Stochastic, 0.25, 12.5, 13.5, 7.25, 18446744073709551615ULL};
  s.faults[0].growth_per_min = 0.125;
  UncertaintySettings u;
  u.samples = 321;
  u.risk = 0.015625;
  u.initial_state = {0.03, 1.5, 2.25};
  u.fault = {0.0625, 0.5, 0.25};
  u.battery = {0.01, 0.02};
  u.motor.heat_transfer_rel_sigma = 0.04;
  u.wind = {1.25, 15.5, 0.75, 12.0};
  u.ambient.temp_sigma_c = 3.5;
  u.process_noise = {1e-4, 0.03125};
  s.uncertainty = u;
  s.environment = Environment{WindForecast{4.5, 359.5}, -12.25};
  s.sensors = SensorSettings{10.0, 0.01, 0.1, 0.25, 1.5, 0.75};
  s.dm = DmSettings{0.5, {0.05, 0.95}, 3, 12.5};
  s.truth = TruthSettings{-0.15, std::nullopt, 0.25};
  s.objective = {0.5, 0.125, 2.0};
  s.extensions["x-editor"] =
      R"({"layers":["a","b"],"zoom":3.5})";  // as loading stores it: compact, keys sorted
  s.extensions["x-flag"] = "true";
  const Scenario back = reloaded(s);
  EXPECT_EQ(back, s);
  EXPECT_EQ(back.waypoints[1].x_m, 0.1 + 0.2);
  EXPECT_EQ(back.simulation.seed, 18446744073709551615ULL);
}

TEST(ScenarioIo, ExtensionsAreWrittenBackAfterTheStandardKeys) {
  json j = test::paperScenarioJson(7);
  j["x-editor"] = {{"zoom", 3}, {"pinned", {1, 2}}};
  const auto r = test::parseScenario(j);
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  const std::string text = writeScenarioText(*r.scenario);
  const auto out = nlohmann::ordered_json::parse(text);
  EXPECT_EQ(json(out["x-editor"]), j["x-editor"]);
  EXPECT_EQ(out.items().begin().key(), "fileType");
  EXPECT_GT(text.find("\"x-editor\""), text.find("\"planning\""));
  EXPECT_EQ(reloaded(*r.scenario), *r.scenario);
}

TEST_F(ScratchDir, SaveThenLoadGivesAnEqualScenario) {
  const auto s = *loadScenarioFile(test::kSourceDir / "scenarios" / "paper-09wp.json").scenario;
  const auto path = dir_ / "saved.json";
  ASSERT_NO_THROW(saveScenarioFile(s, path));
  const auto r = loadScenarioFile(path);
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  EXPECT_EQ(*r.scenario, s);
  EXPECT_EQ(test::fileText(path), writeScenarioText(s));
}

TEST_F(ScratchDir, SaveReplacesAnExistingFileAndLeavesNoTemporaryFile) {
  const auto path = dir_ / "mission.json";
  { std::ofstream(path) << "old contents"; }
  Scenario s = *loadScenarioFile(test::kSourceDir / "scenarios" / "paper-07wp.json").scenario;
  s.name = "replaced";
  ASSERT_NO_THROW(saveScenarioFile(s, path));
  EXPECT_EQ(loadScenarioFile(path).scenario->name, "replaced");
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(dir_)) entries.push_back(e.path().filename().string());
  EXPECT_EQ(entries, std::vector<std::string>{"mission.json"});
}

TEST_F(ScratchDir, SaveIntoAMissingDirectoryFailsWithAReason) {
  const auto s = *loadScenarioFile(test::kSourceDir / "scenarios" / "paper-07wp.json").scenario;
  const auto path = dir_ / "no" / "such" / "dir.json";
  try {
    saveScenarioFile(s, path);
    ADD_FAILURE() << "saved into a missing directory";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create"), std::string::npos) << e.what();
    EXPECT_EQ(e.where(), path.string());
  }
  EXPECT_THROW(saveScenarioFile(s, dir_ / "no" / "x.json"), Error);
}

TEST(ScenarioIo, MissingFileAndDirectoryAreIssues) {
  auto r = loadScenarioFile(test::kDataDir / "does_not_exist.json");
  ASSERT_EQ(r.issues.size(), 1u);
  EXPECT_NE(r.issues[0].message.find("no such file"), std::string::npos);
  r = loadScenarioFile(test::kDataDir);
  ASSERT_EQ(r.issues.size(), 1u);
  EXPECT_NE(r.issues[0].message.find("not a regular file"), std::string::npos);
}

TEST(ScenarioIo, HugeInputIsRejectedBeforeParsing) {
  std::string huge = test::fileText(test::kSourceDir / "scenarios" / "paper-10wp.json");
  huge.insert(1, std::string(17u << 20, ' '));
  const auto r = parseScenarioText(huge, test::kDataDir);
  ASSERT_EQ(r.issues.size(), 1u);
  EXPECT_NE(r.issues[0].message.find("larger than 16 MiB"), std::string::npos);
}

TEST(ScenarioIo, EveryTruncationIsAnIssueNotACrash) {
  const std::string text = test::fileText(test::kSourceDir / "scenarios" / "paper-07wp.json");
  ASSERT_EQ(text.back(), '\n');
  const std::string body = text.substr(0, text.size() - 1);  // up to the closing brace
  for (std::size_t n = 0; n < body.size(); ++n) {
    const auto r = parseScenarioText(std::string_view(body).substr(0, n), test::kDataDir);
    ASSERT_FALSE(r.ok()) << "truncated at " << n;
    ASSERT_FALSE(r.issues.empty()) << "truncated at " << n;
  }
  EXPECT_TRUE(parseScenarioText(body, test::kDataDir).ok());
}

TEST(ScenarioIo, RandomBytesAndBitFlipsGiveIssuesNotCrashes) {
  const std::string text = test::fileText(test::kSourceDir / "scenarios" / "paper-07wp.json");
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 200; ++trial) {
    std::string noise(1 + trial * 7, '\0');
    for (auto& c : noise) c = static_cast<char>(byte(rng));
    EXPECT_FALSE(parseScenarioText(noise, test::kDataDir).ok());
  }
  std::uniform_int_distribution<std::size_t> pos(0, text.size() - 1);
  int still_valid = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::string t = text;
    t[pos(rng)] = static_cast<char>(byte(rng));
    const auto r = parseScenarioText(t, test::kDataDir);
    EXPECT_EQ(r.ok(), r.issues.empty());
    still_valid += r.ok();
  }
  EXPECT_LT(still_valid, 250) << "most single-byte corruptions must be detected";
}

TEST(ScenarioIo, DeepNestingIsRejectedAnywhere) {
  auto r = parseScenarioText(std::string(100000, '['), test::kDataDir);
  ASSERT_EQ(r.issues.size(), 1u);
  EXPECT_NE(r.issues[0].message.find("nesting deeper than 64 levels"), std::string::npos);
  json j = test::paperScenarioJson(7);
  json deep = 1;
  for (int i = 0; i < 70; ++i) deep = json::array({deep});
  j["x-deep"] = deep;
  r = test::parseScenario(j);
  ASSERT_EQ(r.issues.size(), 1u);
  EXPECT_NE(r.issues[0].message.find("nesting deeper"), std::string::npos);
  // The same brackets inside a string are text, not nesting.
  j["x-deep"] = std::string(100000, '[');
  EXPECT_TRUE(test::parseScenario(j).ok());
}

TEST(ScenarioIo, NonObjectDocumentsAreIssues) {
  for (const char* text : {"", "null", "42", "\"pdm-scenario\"", "[]", "{}"}) {
    const auto r = parseScenarioText(text, test::kDataDir);
    EXPECT_FALSE(r.ok()) << text;
    EXPECT_FALSE(r.issues.empty()) << text;
  }
  EXPECT_ISSUE(parseScenarioText("{}", test::kDataDir).issues, "/fileType", "required key missing");
}

TEST(ScenarioIo, ManyBadWaypointsAreCappedNotExhaustingMemory) {
  json j = test::paperScenarioJson(7);
  for (int i = 0; i < 5000; ++i) j["waypoints"].push_back({{"id", 100 + i}, {"x_m", "far"}});
  const auto r = test::parseScenario(j);
  ASSERT_EQ(r.issues.size(), IssueList::kMaxKept + 1);
  EXPECT_NE(r.issues.back().message.find("more problems not listed"), std::string::npos);
}

}  // namespace
}  // namespace pdm
