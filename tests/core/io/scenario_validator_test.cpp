// SPDX-License-Identifier: GPL-3.0-or-later
// validate() on Scenarios in memory (io/scenario_validator.h): one test per family of rules, each checking
// the issue it expects and that the whole list equals the loader's for the same scenario written to JSON
// (the station's former round trip, kept here as the oracle: same paths, messages and order).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/scenario_validator.h"
#include "io_test_support.h"

namespace pdm {
namespace {

using test::describe;
using test::hasIssue;

Scenario loaded(const std::string& name) {
  const auto r = loadScenarioFile(test::kSourceDir / "scenarios" / name);
  EXPECT_TRUE(r.ok()) << name << describe(r.issues);
  return r.scenario.value_or(Scenario{});
}

Scenario paper() {
  return loaded("paper-10wp.json");
}

// The loader's issues for `s` written to JSON with its vehicle inline (a fitted cell named where it was
// found, since the text has no file to be relative to).
std::vector<LoadIssue> roundTrip(const Scenario& s) {
  Scenario copy = s;
  copy.vehicle_ref.clear();
  if (!copy.vehicle.battery_cell_path.empty())
    copy.vehicle.battery_cell_file = copy.vehicle.battery_cell_path;
  return parseScenarioText(writeScenarioText(copy), {}).issues;
}

// validate() reports `path` with `words`, and exactly what the loader reports.
void expectIssue(const Scenario& s, const std::string& path, const std::string& words) {
  const std::vector<LoadIssue> issues = validate(s);
  EXPECT_TRUE(hasIssue(issues, path, words)) << path << ": " << words << describe(issues);
  EXPECT_EQ(issues, roundTrip(s)) << "validate():" << describe(issues)
                                  << "\nloader:" << describe(roundTrip(s));
}

Scenario kinematic() {
  Scenario s;
  s.name = "k";
  s.vehicle_ref = "kinematic";
  s.kinematic = KinematicSettings{};
  s.kinematic->budget = 12.5;
  s.kinematic->end_id = 3;
  s.home = {0.0, 0.0, 0.0};
  for (int id = 1; id <= 3; ++id) {
    Waypoint w;
    w.id = id;
    w.x_m = 3.0 * (id - 1);
    w.reward = id == 2 ? 5.0 : 0.0;
    s.waypoints.push_back(w);
  }
  s.initial_route = {1, 3};
  return s;
}

}  // namespace

TEST(ScenarioValidator, EveryBundledScenarioIsValidAsTheLoaderSays) {
  for (const auto& entry : std::filesystem::directory_iterator(test::kSourceDir / "scenarios")) {
    if (entry.path().extension() != ".json") continue;
    const Scenario s = loaded(entry.path().filename().string());
    EXPECT_TRUE(validate(s).empty()) << entry.path() << describe(validate(s));
    EXPECT_EQ(validate(s), roundTrip(s)) << entry.path();
  }
  EXPECT_TRUE(validate(kinematic()).empty()) << describe(validate(kinematic()));
}

TEST(ScenarioValidator, ReportsValuesOutOfRange) {
  Scenario s = paper();
  s.home.lat_deg = 95.0;
  expectIssue(s, "/home/lat_deg", "must be in [-90, 90]");
  s = paper();
  s.waypoints[2].reward = -1.0;
  expectIssue(s, "/waypoints/2/reward", "must be >= 0");
  s = paper();
  s.simulation.dt_s = 0.0;
  expectIssue(s, "/simulation/dt_s", "must be in (0, 60]");
  s = paper();
  s.objective.energy_cost = -0.5;
  expectIssue(s, "/planning/objective/energy_cost", "must be >= 0");
  s = paper();
  s.waypoints[1].x_m = std::numeric_limits<double>::quiet_NaN();  // written as null
  expectIssue(s, "/waypoints/1/x_m", "must be a number (found null)");
}

TEST(ScenarioValidator, ReportsDuplicateAndMissingIdsAndRouteReferences) {
  Scenario s = paper();
  s.waypoints[3].id = s.waypoints[2].id;
  expectIssue(s, "/waypoints/3/id", "duplicate id");
  s = paper();
  s.waypoints[0].id = 99;
  expectIssue(s, "/waypoints", "must contain the home waypoint, id 1");
  s = paper();
  s.initial_route.insert(s.initial_route.begin() + 1, 42);
  expectIssue(s, "/initial_route/1", "waypoint 42 is not defined");
  s = paper();
  s.initial_route.front() = 2;
  s.initial_route.back() = 3;
  expectIssue(s, "/initial_route/0", "the route starts at home");
  expectIssue(s, "/initial_route/" + std::to_string(s.initial_route.size() - 1), "the route ends at home");
  s.initial_route = {1};
  expectIssue(s, "/initial_route", "must start and end at home");
}

TEST(ScenarioValidator, ReportsAirspeedsTheVehicleCannotFly) {
  Scenario s = paper();
  s.waypoints[4].airspeed_mps = 5.0;
  expectIssue(s, "/waypoints/4/airspeed_mps", "must be > stall speed");
  s.waypoints[4].airspeed_mps = 500.0;
  expectIssue(s, "/waypoints/4/airspeed_mps", "must be < twice the cruise speed");
}

TEST(ScenarioValidator, ReportsFaultsOnMissingMotorsLegsAndImprovingEfficiency) {
  Scenario s = paper();
  ASSERT_FALSE(s.faults.empty());
  s.faults[0].motor = 3;
  expectIssue(s, "/faults/0/motor", "must be in [1, 2]");
  s = paper();
  s.faults[0].efficiency = 1.0;
  expectIssue(s, "/faults/0/efficiency", "a fault cannot improve a motor");
  s = paper();
  s.faults[0].onset.kind = FaultOnset::Kind::Leg;
  s.faults[0].onset.leg_from = 1;
  s.faults[0].onset.leg_to = 1;
  expectIssue(s, "/faults/0/onset/leg", "is not a leg of initial_route");
  s = paper();
  s.faults[0].onset.kind = FaultOnset::Kind::Time;
  s.faults[0].onset.time_s = -1.0;
  expectIssue(s, "/faults/0/onset/time_s", "must be >= 0");
}

TEST(ScenarioValidator, ReportsUncertaintySettings) {
  Scenario s = paper();
  s.simulation.mode = SimulationMode::Stochastic;
  s.uncertainty.reset();
  expectIssue(s, "/uncertainty", "is required when simulation.mode is \"stochastic\"");
  s.uncertainty = UncertaintySettings{};
  s.uncertainty->risk = 1.0;
  s.uncertainty->wind.gust_time_constant_s = 0.0;
  s.uncertainty->battery.capacity_rel_sigma = -0.1;
  expectIssue(s, "/uncertainty/risk", "must be in (0, 1)");
  expectIssue(s, "/uncertainty/wind/gust_time_constant_s", "must be > 0");
  expectIssue(s, "/uncertainty/battery/capacity_rel_sigma", "must be >= 0");
}

TEST(ScenarioValidator, ReportsMissionLoopAndBatteryBlocks) {
  Scenario s = paper();
  s.battery_health = BatteryHealth{2.0, 1.0};
  expectIssue(s, "/battery_health/capacity_fraction", "must be in (0, 1.5]");
  s = paper();
  s.environment = Environment{WindForecast{3.0, 360.0}, 70.0};
  expectIssue(s, "/environment/wind/from_deg", "must be in [0, 360)");
  expectIssue(s, "/environment/ambient_temp_c", "must be in [-60, 60]");
  s = paper();
  s.sensors = SensorSettings{};
  s.sensors->rate_hz = 0.0;
  s.dm = DmSettings{};
  s.dm->deviation_band = {0.9, 0.1};
  s.truth = TruthSettings{-1.0, std::nullopt, std::nullopt};
  expectIssue(s, "/sensors/rate_hz", "must be in (0, 100]");
  expectIssue(s, "/dm/deviation_band", "must have lo < hi");
  expectIssue(s, "/truth/battery/capacity_rel", "must be in (-1, 1]");
}

TEST(ScenarioValidator, ReportsFencesAndRallyPoints) {
  Scenario s = loaded("paper-10wp-fenced.json");
  ASSERT_TRUE(s.geofence.has_value());
  Scenario bad = s;
  bad.geofence->polygons.push_back({false, {{0, 0}, {1, 1}}});
  expectIssue(bad, "/geofence/polygons/" + std::to_string(bad.geofence->polygons.size() - 1) + "/points",
              "a polygon needs at least 3 points (found 2)");
  bad = s;
  bad.geofence->polygons.push_back({false, {{0, 0}, {10, 10}, {10, 0}, {0, 10}}});
  expectIssue(bad, "/geofence/polygons/" + std::to_string(bad.geofence->polygons.size() - 1) + "/points",
              "edges cross");
  bad = s;
  bad.geofence->circles.push_back({false, 0.0, 0.0, 100.0});
  expectIssue(bad, "/geofence/circles/" + std::to_string(bad.geofence->circles.size() - 1),
              "home (0, 0) lies inside this exclusion zone");
  bad = s;
  bad.rally_points = {{2, "a", 1000.0, 0.0, 50.0}, {900, "b", 0.0, 0.0, 50.0}, {900, "c", 0.0, 0.0, 50.0}};
  expectIssue(bad, "/rally_points/0/id", "is a waypoint's");
  expectIssue(bad, "/rally_points/2/id", "duplicate id 900 (also /rally_points/1)");
  bad = s;
  bad.geofence->circles.push_back({false, 5000.0, 5000.0, 100.0});
  bad.rally_points = {{900, "in a no-fly zone", 5000.0, 5000.0, 50.0}};
  expectIssue(bad, "/rally_points/0", "lies inside the exclusion zone /geofence/circles/");
}

TEST(ScenarioValidator, ReportsKinematicSettings) {
  Scenario s = kinematic();
  s.kinematic->end_id = 7;
  expectIssue(s, "/planning/end_id", "waypoint 7 is not defined");
  expectIssue(s, "/initial_route/1", "must be 7: the route ends at planning.end_id");
  s = kinematic();
  s.faults.push_back(MotorFault{});
  s.simulation.mode = SimulationMode::Stochastic;
  s.uncertainty = UncertaintySettings{};
  s.kinematic->budget = -1.0;
  expectIssue(s, "/faults", "motors to fail): must be empty");
  expectIssue(s, "/simulation/mode", "must be \"deterministic\"");
  expectIssue(s, "/uncertainty", "states to be uncertain");
  expectIssue(s, "/planning/budget", "must be >= 0");
  s = kinematic();
  s.kinematic->distance = DistanceKind::Matrix;
  s.kinematic->matrix.assign(9, 1.0);
  s.kinematic->matrix[5] = -2.0;
  expectIssue(s, "/planning/distance/matrix/1/2", "must be >= 0");
}

TEST(ScenarioValidator, ReportsTheInlineVehicle) {
  Scenario s = paper();
  s.vehicle.mass_kg = -1.0;
  expectIssue(s, "/vehicle/parameters/mass_kg/value", "must be");
  s = paper();
  s.vehicle.name.clear();
  expectIssue(s, "/vehicle/name", "must not be empty");
}

TEST(ScenarioValidator, ReportsExtensionKeysThatAreNotExtensions) {
  Scenario s = paper();
  s.extensions["zzz"] = "1";
  expectIssue(s, "/zzz", "unknown key");
}

// Many problems at once: the order of the list is the loader's, and a broken value does not feed the
// checks that depend on it (an invalid id defines nothing, a broken vehicle bounds no airspeed).
TEST(ScenarioValidator, ReportsManyProblemsInTheLoadersOrder) {
  Scenario s = paper();
  s.vehicle.eta_m_nominal = 7.0;
  s.home.alt_amsl_m = 1e6;
  s.waypoints[1].id = 0;
  s.waypoints[2].id = 3;
  s.waypoints[3].id = 3;
  s.waypoints[4].airspeed_mps = 1.0;
  s.waypoints[5].bank_deg = 90.0;
  s.initial_route.push_back(77);
  s.faults[0].efficiency = 0.99;
  s.faults[0].magnitude = 2.0;
  s.simulation.tolerance_z_m = 0.0;
  s.battery_health = BatteryHealth{1.0, 9.0};
  s.dm = DmSettings{};
  s.dm->deviation_samples = 0;
  const auto issues = validate(s);
  EXPECT_GE(issues.size(), 10U) << describe(issues);
  EXPECT_EQ(issues, roundTrip(s)) << "validate():" << describe(issues)
                                  << "\nloader:" << describe(roundTrip(s));
}

}  // namespace pdm
