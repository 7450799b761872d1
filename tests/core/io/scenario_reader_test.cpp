// SPDX-License-Identifier: GPL-3.0-or-later
// The rules of docs/formats.md#scenario-files-pdm-scenario-version-1, one at a time, on mutations of the bundled paper scenario.
#include "io/scenario_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "io/vehicle_io.h"
#include "io_test_support.h"
#include "model/atmosphere.h"

namespace pdm {
namespace {

using nlohmann::json;
using test::describe;
using test::paperScenarioJson;
using test::parseScenario;

std::string oneDecimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// Independent of the loader: docs/formats.md's formula with the ISA density at home altitude + z.
double stallSpeed(const VehicleParams& v, double altitude_amsl_m) {
  const double rho = isaAtmosphere(altitude_amsl_m).density_kgpm3;
  return std::sqrt(2.0 * v.mass_kg * kGravity_mps2 / (rho * v.wing_area_m2 * v.cl_max));
}

TEST(ScenarioReader, PaperScenarioHasTheValuesOfTheFile) {
  const auto r = parseScenario(paperScenarioJson());
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  const Scenario& s = *r.scenario;
  EXPECT_EQ(s.name, "Paper, 10 waypoints");
  EXPECT_EQ(s.vehicle_ref, "edge540");
  EXPECT_EQ(s.vehicle, *bundledVehicle("edge540"));
  EXPECT_EQ(s.home, (GeoHome{37.086, -76.381, 3.0}));
  ASSERT_EQ(s.waypoints.size(), 10u);
  EXPECT_EQ(s.waypoints[0].name, "Home");
  EXPECT_EQ(s.waypoints[2], (Waypoint{3, "", 4500, 4200, 900, 35, 20, 60}));
  EXPECT_EQ(s.waypoints[8], (Waypoint{9, "", 1200, 6200, 500, 25, 30, 85}));
  EXPECT_EQ(s.initial_route, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 1}));
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_EQ(s.faults[0].motor, 2);
  EXPECT_EQ(s.faults[0].efficiency, 0.4);
  EXPECT_EQ(s.faults[0].magnitude, 1.0);
  EXPECT_EQ(s.faults[0].onset, (FaultOnset{FaultOnset::Kind::Leg, 2, 3, 0.325, 0.0}));
  EXPECT_EQ(s.simulation, (SimulationSettings{SimulationMode::Deterministic, 5, 50, 50, 20, 1}));
  EXPECT_EQ(s.objective, (Objective{1, 0, 0}));
  EXPECT_TRUE(s.extensions.empty());
}

TEST(ScenarioReader, RemovingEachRequiredKeyNamesItAndOptionalKeysTakeDefaults) {
  const std::set<std::string> required = {"fileType", "version", "vehicle", "waypoints", "initial_route"};
  const json valid = paperScenarioJson();
  int removed_required = 0;
  for (const auto& [key, value] : valid.items()) {
    json j = valid;
    j.erase(key);
    const auto r = parseScenario(j);
    if (required.count(key)) {
      ++removed_required;
      EXPECT_FALSE(r.ok()) << key;
      EXPECT_ISSUE(r.issues, "/" + key, "required key missing");
      if (key != "initial_route") {
        EXPECT_EQ(r.issues.size(), 1u) << key << describe(r.issues);
      }
      continue;
    }
    ASSERT_TRUE(r.ok()) << key << describe(r.issues);
    const Scenario defaults;
    if (key == "name") {
      EXPECT_EQ(r.scenario->name, "");
    }
    if (key == "home") {
      EXPECT_EQ(r.scenario->home, defaults.home);
    }
    if (key == "faults") {
      EXPECT_TRUE(r.scenario->faults.empty());
    }
    if (key == "simulation") {
      EXPECT_EQ(r.scenario->simulation, defaults.simulation);
    }
    if (key == "planning") {
      EXPECT_EQ(r.scenario->objective, defaults.objective);
    }
  }
  EXPECT_EQ(removed_required, 5);
}

TEST(ScenarioReader, RemovingInitialRouteLeavesNoFaultLegToCheck) {
  json j = paperScenarioJson();
  j.erase("initial_route");
  const auto r = parseScenario(j);
  ASSERT_EQ(r.issues.size(), 1u) << describe(r.issues);
}

TEST(ScenarioReader, RemovingEachWaypointKey) {
  const json valid = paperScenarioJson();
  const std::set<std::string> required = {"id", "x_m", "y_m", "z_m", "reward"};
  for (const auto& [key, value] : valid["waypoints"][3].items()) {
    json j = valid;
    j["waypoints"][3].erase(key);
    const auto r = parseScenario(j);
    if (required.count(key)) {
      EXPECT_ISSUE(r.issues, "/waypoints/3/" + key, "required key missing");
      EXPECT_EQ(r.issues.size(), 1u) << key << describe(r.issues);
    } else {
      ASSERT_TRUE(r.ok()) << key << describe(r.issues);
      const auto& w = r.scenario->waypoints[3];
      const auto& v = r.scenario->vehicle;
      if (key == "airspeed_mps") {
        EXPECT_EQ(w.airspeed_mps, v.default_airspeed_mps);
      }
      if (key == "bank_deg") {
        EXPECT_EQ(w.bank_deg, v.default_bank_deg);
      }
    }
  }
  json j = valid;
  j["waypoints"][0].erase("name");
  ASSERT_TRUE(parseScenario(j).ok());
  EXPECT_EQ(parseScenario(j).scenario->waypoints[0].name, "");
}

TEST(ScenarioReader, RemovingEachKeyOfHomeFaultAndOnset) {
  const json valid = paperScenarioJson();
  for (const auto& [key, value] : valid["home"].items()) {
    json j = valid;
    j["home"].erase(key);
    EXPECT_ISSUE(parseScenario(j).issues, "/home/" + key, "required key missing");
  }
  for (const auto& [key, value] : valid["faults"][0].items()) {
    json j = valid;
    j["faults"][0].erase(key);
    EXPECT_ISSUE(parseScenario(j).issues, "/faults/0/" + key, "required key missing");
  }
  for (const auto& [key, value] : valid["faults"][0]["onset"].items()) {
    json j = valid;
    j["faults"][0]["onset"].erase(key);
    EXPECT_ISSUE(parseScenario(j).issues, "/faults/0/onset/" + key, "required key missing");
  }
  json j = valid;
  j["faults"][0]["onset"] = json::object();
  EXPECT_ISSUE(parseScenario(j).issues, "/faults/0/onset", "must give either");
}

TEST(ScenarioReader, SimulationAndPlanningKeysAreEachOptional) {
  const json valid = paperScenarioJson();
  const Scenario defaults;
  for (const auto& [key, value] : valid["simulation"].items()) {
    json j = valid;
    j["simulation"].erase(key);
    EXPECT_TRUE(parseScenario(j).ok()) << key;
  }
  json j = valid;
  j["simulation"] = {{"seed", 7}};
  auto r = parseScenario(j);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.scenario->simulation.seed, 7u);
  EXPECT_EQ(r.scenario->simulation.dt_s, defaults.simulation.dt_s);
  j = valid;
  j["planning"] = {{"objective", {{"health_cost", 0.25}}}};
  r = parseScenario(j);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.scenario->objective, (Objective{1.0, 0.25, 0.0}));
}

TEST(ScenarioReader, WrongTypesAreErrors) {
  const json valid = paperScenarioJson();
  for (const auto& [key, value] : valid.items()) {
    json j = valid;
    j[key] = true;
    const auto r = parseScenario(j);
    EXPECT_FALSE(r.ok()) << key;
    EXPECT_ISSUE(r.issues, "/" + key, "must be");
  }
  for (const auto& [key, value] : valid["waypoints"][1].items()) {
    json j = valid;
    j["waypoints"][1][key] = key == "name" ? json(3) : json("3");
    EXPECT_ISSUE(parseScenario(j).issues, "/waypoints/1/" + key, "must be a");
  }
  json j = valid;
  j["waypoints"][1]["id"] = 2.0;
  EXPECT_ISSUE(parseScenario(j).issues, "/waypoints/1/id", "must be an integer (found number)");
  j = valid;
  j["waypoints"][4] = "wp5";
  EXPECT_ISSUE(parseScenario(j).issues, "/waypoints/4", "must be an object (found string)");
  j = valid;
  j["initial_route"][2] = "3";
  EXPECT_ISSUE(parseScenario(j).issues, "/initial_route/2", "must be an integer (found string)");
  j = valid;
  j["faults"][0]["onset"]["leg"] = "2-3";
  EXPECT_ISSUE(parseScenario(j).issues, "/faults/0/onset/leg", "must be an array");
  j = valid;
  j["simulation"]["seed"] = 1.5;
  EXPECT_ISSUE(parseScenario(j).issues, "/simulation/seed", "must be a non-negative integer");
  EXPECT_ISSUE(parseScenario(json::array()).issues, "", "must be an object (found array)");
  EXPECT_ISSUE(parseScenario(json("text")).issues, "", "must be an object (found string)");
}

TEST(ScenarioReader, NonFiniteNumbersAreErrors) {
  json j = paperScenarioJson();
  j["waypoints"][2]["x_m"] = std::numeric_limits<double>::infinity();
  j["home"]["lat_deg"] = std::numeric_limits<double>::quiet_NaN();
  j["x-cache"] = json::array({1.0, -std::numeric_limits<double>::infinity()});
  const auto r = parseScenarioJson(j, test::kDataDir);
  EXPECT_ISSUE(r.issues, "/waypoints/2/x_m", "must be finite");
  EXPECT_ISSUE(r.issues, "/home/lat_deg", "must be finite");
  EXPECT_ISSUE(r.issues, "/x-cache/1", "must be finite");
  EXPECT_EQ(r.issues.size(), 3u) << describe(r.issues);
  // In text: overflowing literals, NaN and Infinity are rejected with the position.
  const std::string text = test::fileText(test::kSourceDir / "scenarios" / "paper-10wp.json");
  for (const std::string bad : {"1e999", "-1e400", "NaN", "Infinity"}) {
    std::string t = text;
    const auto pos = t.find("\"x_m\": 4500");
    t.replace(pos + 7, 4, bad);
    const auto rr = parseScenarioText(t, test::kDataDir);
    ASSERT_EQ(rr.issues.size(), 1u) << bad << describe(rr.issues);
    EXPECT_NE(rr.issues[0].message.find("at byte"), std::string::npos) << rr.issues[0].message;
  }
}

TEST(ScenarioReader, UnknownKeysAreErrorsEverywhere) {
  json j = paperScenarioJson();
  j["colour"] = 1;
  j["home"]["elevation"] = 1;
  j["waypoints"][1]["speed"] = 1;
  j["faults"][0]["severity"] = 1;
  j["faults"][0]["onset"]["when"] = 1;
  j["simulation"]["solver"] = 1;
  j["simulation"]["tolerance_m"]["w"] = 1;
  j["planning"]["planner"] = 1;
  j["planning"]["objective"]["risk"] = 1;
  const auto r = parseScenario(j);
  for (const char* path :
       {"/colour", "/home/elevation", "/waypoints/1/speed", "/faults/0/severity", "/faults/0/onset/when",
        "/simulation/solver", "/simulation/tolerance_m/w", "/planning/planner", "/planning/objective/risk"})
    EXPECT_ISSUE(r.issues, path, "unknown key (only keys starting with \"x-\" may be added)");
  EXPECT_EQ(r.issues.size(), 9u) << describe(r.issues);
}

TEST(ScenarioReader, XKeysAreAcceptedAndTopLevelOnesKept) {
  json j = paperScenarioJson();
  j["x-editor"] = {{"zoom", 3}, {"layers", {"map", "grid"}}};
  j["x-note"] = "drawn by hand";
  j["waypoints"][1]["x-colour"] = "red";
  j["faults"][0]["onset"]["x-why"] = "paper";
  j["simulation"]["x-solver"] = "cvode";
  const auto r = parseScenario(j);
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  const auto& ext = r.scenario->extensions;
  ASSERT_EQ(ext.size(), 2u);
  EXPECT_EQ(json::parse(ext.at("x-editor")), j["x-editor"]);
  EXPECT_EQ(json::parse(ext.at("x-note")), "drawn by hand");
}

struct RangeCase {
  const char* pointer;  // JSON pointer of the value to replace
  json value;
  const char* message;  // expected part of the issue at pointer
};

TEST(ScenarioReader, EveryOutOfRangeValueIsAnError) {
  const std::vector<RangeCase> cases = {
      {"/waypoints/2/x_m", 1.5e6, "must be in [-1000000, 1000000]"},
      {"/waypoints/2/y_m", -1.0e6 - 1, "must be in [-1000000, 1000000]"},
      {"/waypoints/2/z_m", -501, "must be in [-500, 20000]"},
      {"/waypoints/2/z_m", 20001, "must be in [-500, 20000]"},
      {"/waypoints/2/reward", -0.5, "must be >= 0"},
      {"/waypoints/2/bank_deg", 0, "must be in (0, 60]"},
      {"/waypoints/2/bank_deg", 60.5, "must be in (0, 60]"},
      {"/waypoints/2/airspeed_mps", 0, "must be > 0"},
      {"/waypoints/2/id", 0, "must be in [1, 2147483647]"},
      {"/waypoints/2/id", -3, "must be in [1, 2147483647]"},
      {"/waypoints/2/id", 4294967296LL, "must be in [1, 2147483647]"},
      {"/home/lat_deg", 90.5, "must be in [-90, 90]"},
      {"/home/lon_deg", -181, "must be in [-180, 180]"},
      {"/home/alt_amsl_m", -600, "must be in [-500, 10000]"},
      {"/faults/0/motor", 3, "must be in [1, 2]"},
      {"/faults/0/motor", 0, "must be in [1, 2]"},
      {"/faults/0/efficiency", 0, "must be in (0, 1]"},
      {"/faults/0/efficiency", 1.2, "must be in (0, 1]"},
      {"/faults/0/efficiency", 0.9, "must be <= the vehicle's nominal motor efficiency eta_m_nominal 0.85"},
      {"/faults/0/magnitude", 1.01, "must be in [0, 1]"},
      {"/faults/0/magnitude", -0.1, "must be in [0, 1]"},
      {"/faults/0/onset/fraction", 1.5, "must be in [0, 1]"},
      {"/faults/0/onset/fraction", -0.01, "must be in [0, 1]"},
      {"/faults/0/type", "bird_strike", "unknown fault type \"bird_strike\" (known: motor_failure)"},
      {"/simulation/dt_s", 0, "must be in (0, 60]"},
      {"/simulation/dt_s", 61, "must be in (0, 60]"},
      {"/simulation/tolerance_m/x", 0, "must be > 0"},
      {"/simulation/tolerance_m/y", -1, "must be > 0"},
      {"/simulation/tolerance_m/z", 0, "must be > 0"},
      {"/simulation/seed", -1, "must be a non-negative integer"},
      {"/simulation/mode", "random", "must be \"deterministic\" or \"stochastic\""},
      {"/planning/objective/reward", -1, "must be >= 0"},
      {"/planning/objective/health_cost", -1, "must be >= 0"},
      {"/planning/objective/energy_cost", -1, "must be >= 0"},
      {"/fileType", "pdm-vehicle", "must be \"pdm-scenario\" (found \"pdm-vehicle\")"},
      {"/version", 0, "must be a version >= 1"},
      {"/vehicle", "", "must not be empty"},
  };
  for (const auto& c : cases) {
    json j = paperScenarioJson();
    j[json::json_pointer(c.pointer)] = c.value;
    const auto r = parseScenario(j);
    EXPECT_FALSE(r.ok()) << c.pointer << " = " << c.value;
    EXPECT_ISSUE(r.issues, c.pointer, c.message);
  }
}

TEST(ScenarioReader, BoundaryValuesAreAccepted) {
  const std::vector<std::pair<const char*, json>> cases = {
      {"/waypoints/2/bank_deg", 60},      {"/waypoints/2/reward", 0},
      {"/waypoints/2/x_m", -1e6},         {"/waypoints/2/z_m", -500},
      {"/faults/0/efficiency", 0.85},     {"/faults/0/magnitude", 0},  // 0.85: edge540 eta_m_nominal
      {"/faults/0/onset/fraction", 0},    {"/faults/0/onset/fraction", 1},
      {"/simulation/dt_s", 60},           {"/simulation/seed", 18446744073709551615ULL},
      {"/home/lat_deg", -90},
  };  // "stochastic" needs an uncertainty block: MissionBlocksReader.StochasticModeNeedsTheUncertaintyBlock
  for (const auto& [pointer, value] : cases) {
    json j = paperScenarioJson();
    j[json::json_pointer(pointer)] = value;
    const auto r = parseScenario(j);
    EXPECT_TRUE(r.ok()) << pointer << " = " << value << describe(r.issues);
  }
}

TEST(ScenarioReader, AirspeedMustExceedTheStallSpeedAtTheWaypointAltitude) {
  const json valid = paperScenarioJson();
  const auto v = *bundledVehicle("edge540");
  const double z = valid["waypoints"][3]["z_m"].get<double>();
  const double stall = stallSpeed(v, 3.0 + z);
  json j = valid;
  j["waypoints"][3]["airspeed_mps"] = stall - 0.3;
  auto r = parseScenario(j);
  ASSERT_EQ(r.issues.size(), 1u) << describe(r.issues);
  EXPECT_EQ(r.issues[0].toString(), "/waypoints/3/airspeed_mps: must be > stall speed " + oneDecimal(stall));
  j["waypoints"][3]["airspeed_mps"] = stall + 0.01;
  EXPECT_TRUE(parseScenario(j).ok());
  // Thinner air raises the stall speed: a speed that flies low stalls high.
  const double low = stallSpeed(v, 3.0);
  const double high = stallSpeed(v, 3.0 + 15000.0);
  ASSERT_LT(low + 2.0, high);
  j["waypoints"][3]["airspeed_mps"] = (low + high) / 2;
  j["waypoints"][3]["z_m"] = 0;
  EXPECT_TRUE(parseScenario(j).ok());
  j["waypoints"][3]["z_m"] = 15000;
  EXPECT_ISSUE(parseScenario(j).issues, "/waypoints/3/airspeed_mps",
               "must be > stall speed " + oneDecimal(high));
  // Home altitude counts too: a speed that flies at z = 0 above a sea-level home stalls above a 9 km one.
  j["waypoints"][3]["z_m"] = 0;
  j["waypoints"][3]["airspeed_mps"] = (low + stallSpeed(v, 9000)) / 2;
  EXPECT_TRUE(parseScenario(j).ok());
  j["home"]["alt_amsl_m"] = 9000;
  EXPECT_ISSUE(parseScenario(j).issues, "/waypoints/3/airspeed_mps",
               "must be > stall speed " + oneDecimal(stallSpeed(v, 9000)));
}

TEST(ScenarioReader, AirspeedMustBeBelowTwiceTheCruiseSpeed) {
  json j = paperScenarioJson();
  const double vc = bundledVehicle("edge540")->cruise_speed_mps;
  j["waypoints"][1]["airspeed_mps"] = 2 * vc;
  EXPECT_ISSUE(parseScenario(j).issues, "/waypoints/1/airspeed_mps",
               "must be < twice the cruise speed (" + oneDecimal(2 * vc) + ")");
  j["waypoints"][1]["airspeed_mps"] = 2 * vc - 0.1;
  EXPECT_TRUE(parseScenario(j).ok());
}

TEST(ScenarioReader, DefaultAirspeedOfTheVehicleIsCheckedToo) {
  json j = paperScenarioJson();
  json vehicle = test::edge540Json();
  vehicle["parameters"]["default_airspeed_mps"]["value"] = 20;
  j["vehicle"] = vehicle;
  j["waypoints"][5].erase("airspeed_mps");
  j["waypoints"][5]["z_m"] = 15000;
  const auto r = parseScenario(j);
  ASSERT_EQ(r.issues.size(), 1u) << describe(r.issues);
  EXPECT_EQ(r.issues[0].path, "/waypoints/5/airspeed_mps");
  EXPECT_NE(r.issues[0].message.find("the vehicle's default airspeed 20.0 must be > stall speed"),
            std::string::npos)
      << r.issues[0].message;
}

TEST(ScenarioReader, WaypointIdsAreUniqueAndHomeExists) {
  json j = paperScenarioJson();
  j["waypoints"][6]["id"] = 3;
  EXPECT_ISSUE(parseScenario(j).issues, "/waypoints/6/id", "duplicate id 3 (also /waypoints/2)");
  j = paperScenarioJson();
  j["waypoints"][0]["id"] = 11;
  j["initial_route"] = {11, 2, 3, 11};
  j["faults"] = json::array();
  const auto r = parseScenario(j);
  EXPECT_ISSUE(r.issues, "/waypoints", "must contain the home waypoint, id 1");
  EXPECT_ISSUE(r.issues, "/initial_route/0", "must be 1: the route starts at home");
  j = paperScenarioJson();
  j["waypoints"] = json::array();
  EXPECT_ISSUE(parseScenario(j).issues, "/waypoints", "must not be empty");
}

TEST(ScenarioReader, InitialRouteRules) {
  const json valid = paperScenarioJson();
  json j = valid;
  j["initial_route"][4] = 42;
  EXPECT_ISSUE(parseScenario(j).issues, "/initial_route/4", "waypoint 42 is not defined");
  j = valid;
  j["initial_route"] = {2, 3, 1};
  j["faults"][0]["onset"]["leg"] = {2, 3};
  EXPECT_ISSUE(parseScenario(j).issues, "/initial_route/0", "must be 1: the route starts at home");
  j = valid;
  j["initial_route"] = {1, 2, 3};
  EXPECT_ISSUE(parseScenario(j).issues, "/initial_route/2", "must be 1: the route ends at home");
  j = valid;
  j["initial_route"] = {1};
  j["faults"] = json::array();
  EXPECT_ISSUE(parseScenario(j).issues, "/initial_route", "must start and end at home");
  j["initial_route"] = {1, 1};
  EXPECT_TRUE(parseScenario(j).ok());
}

TEST(ScenarioReader, FaultLegMustBeConsecutiveInTheInitialRoute) {
  const json valid = paperScenarioJson();
  const auto legIssues = [&](json leg) {
    json j = valid;
    j["faults"][0]["onset"]["leg"] = leg;
    return parseScenario(j).issues;
  };
  EXPECT_TRUE(legIssues({2, 3}).empty());
  EXPECT_TRUE(legIssues({10, 1}).empty());
  EXPECT_ISSUE(legIssues({3, 2}), "/faults/0/onset/leg", "3 -> 2 is not a leg of initial_route");
  EXPECT_ISSUE(legIssues({2, 4}), "/faults/0/onset/leg", "2 -> 4 is not a leg of initial_route");
  EXPECT_ISSUE(legIssues({2, 3, 4}), "/faults/0/onset/leg", "must be a pair");
  EXPECT_ISSUE(legIssues({2, "3"}), "/faults/0/onset/leg/1", "must be an integer");
}

TEST(ScenarioReader, FaultOnsetByTime) {
  json j = paperScenarioJson();
  j["faults"][0]["onset"] = {{"time_s", 600}};
  j["faults"][0]["magnitude"] = 0.5;
  auto r = parseScenario(j);
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  EXPECT_EQ(r.scenario->faults[0].onset.kind, FaultOnset::Kind::Time);
  EXPECT_EQ(r.scenario->faults[0].onset.time_s, 600.0);
  EXPECT_EQ(r.scenario->faults[0].magnitude, 0.5);
  j["faults"][0]["onset"] = {{"time_s", -1}};
  EXPECT_ISSUE(parseScenario(j).issues, "/faults/0/onset/time_s", "must be >= 0");
  j["faults"][0]["onset"] = {{"time_s", 5}, {"leg", {2, 3}}, {"fraction", 0.5}};
  r = parseScenario(j);
  ASSERT_EQ(r.issues.size(), 1u) << describe(r.issues);
  EXPECT_EQ(r.issues[0].toString(),
            "/faults/0/onset: give either \"leg\" and \"fraction\" or \"time_s\", not both");
}

TEST(ScenarioReader, UnknownVehicleNameListsTheBundledOnes) {
  json j = paperScenarioJson();
  j["vehicle"] = "cessna172";
  const auto r = parseScenario(j);
  ASSERT_EQ(r.issues.size(), 1u) << describe(r.issues);
  EXPECT_EQ(r.issues[0].path, "/vehicle");
  EXPECT_NE(r.issues[0].message.find("unknown vehicle \"cessna172\""), std::string::npos);
  EXPECT_NE(r.issues[0].message.find("edge540"), std::string::npos) << r.issues[0].message;
  j["vehicle"] = 17;
  EXPECT_ISSUE(parseScenario(j).issues, "/vehicle", "must be a bundled vehicle name, a path or an object");
}

TEST(ScenarioReader, VehicleByPathIsRelativeToTheBaseDirectory) {
  json j = paperScenarioJson();
  j["vehicle"] = "vehicles/test_uav.json";
  const auto r = parseScenario(j);
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  EXPECT_EQ(r.scenario->vehicle_ref, "vehicles/test_uav.json");
  EXPECT_EQ(r.scenario->vehicle.name, "test-uav");
  // Another base directory does not hold it.
  const auto elsewhere = parseScenarioText(j.dump(), test::kSourceDir);
  ASSERT_EQ(elsewhere.issues.size(), 1u);
  EXPECT_EQ(elsewhere.issues[0].path, "/vehicle");
  EXPECT_NE(elsewhere.issues[0].message.find("vehicles/test_uav.json: cannot read"), std::string::npos)
      << elsewhere.issues[0].message;
  // A bare file name ending in .json is a path as well.
  j["vehicle"] = "test_uav.json";
  EXPECT_TRUE(parseScenarioText(j.dump(), test::kDataDir / "vehicles").ok());
}

TEST(ScenarioReader, InlineVehicleIsParsedWithPathsUnderVehicle) {
  json j = paperScenarioJson();
  json vehicle = test::edge540Json();
  vehicle.erase("fileType");
  vehicle.erase("version");
  vehicle["name"] = "inline-uav";
  j["vehicle"] = vehicle;
  auto r = parseScenario(j);
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  EXPECT_EQ(r.scenario->vehicle_ref, "");
  EXPECT_EQ(r.scenario->vehicle.name, "inline-uav");
  j["vehicle"]["parameters"]["wing_area_m2"]["value"] = 0;
  j["vehicle"]["battery_cell"].erase("Ccp");
  r = parseScenario(j);
  EXPECT_ISSUE(r.issues, "/vehicle/parameters/wing_area_m2/value", "must be > 0");
  EXPECT_ISSUE(r.issues, "/vehicle/battery_cell/Ccp", "required key missing");
  EXPECT_EQ(r.issues.size(), 2u) << "no stall checks without a vehicle" << describe(r.issues);
}

TEST(ScenarioReader, NewerVersionSaysSo) {
  json j = paperScenarioJson();
  j["version"] = 2;
  j["a-key-of-version-2"] = true;
  const auto r = parseScenario(j);
  ASSERT_EQ(r.issues.size(), 1u) << describe(r.issues);
  EXPECT_EQ(r.issues[0].toString(), "/version: version 2 is newer than this program supports (1)");
  j["version"] = "1";
  EXPECT_ISSUE(parseScenario(j).issues, "/version", "must be an integer (found string)");
}

TEST(ScenarioReader, AllProblemsAreReportedAtOnce) {
  json j = paperScenarioJson();
  j["waypoints"][1]["bank_deg"] = 75;
  j["waypoints"][4]["reward"] = -5;
  j["waypoints"][7].erase("x_m");
  j["initial_route"][5] = 42;
  j["simulation"]["dt_s"] = 0;
  j["planning"]["objective"]["reward"] = "high";
  j["colour"] = "red";
  const auto r = parseScenario(j);
  EXPECT_FALSE(r.scenario.has_value());
  EXPECT_ISSUE(r.issues, "/waypoints/1/bank_deg", "must be in (0, 60]");
  EXPECT_ISSUE(r.issues, "/waypoints/4/reward", "must be >= 0");
  EXPECT_ISSUE(r.issues, "/waypoints/7/x_m", "required key missing");
  EXPECT_ISSUE(r.issues, "/initial_route/5", "waypoint 42 is not defined");
  EXPECT_ISSUE(r.issues, "/simulation/dt_s", "must be in (0, 60]");
  EXPECT_ISSUE(r.issues, "/planning/objective/reward", "must be a number");
  EXPECT_ISSUE(r.issues, "/colour", "unknown key");
  EXPECT_EQ(r.issues.size(), 7u) << describe(r.issues);
}

TEST(ScenarioReader, JsonPointersEscapeSlashAndTilde) {
  json j = paperScenarioJson();
  j["a/b~c"] = 1;
  EXPECT_ISSUE(parseScenario(j).issues, "/a~1b~0c", "unknown key");
}

}  // namespace
}  // namespace pdm
