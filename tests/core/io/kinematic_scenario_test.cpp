// SPDX-License-Identifier: GPL-3.0-or-later
// The kinematic vehicle's scenario keys (docs/formats.md#the-kinematic-vehicle-and-the-orienteering-literatures-files, io/kinematic_settings_io.h): "vehicle":
// "kinematic" (or {"model": "kinematic"}) with planning.distance / budget / end_id; those keys refused
// without it; the blocks a point cannot have refused with it; every problem under its JSON pointer.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/scenario_io.h"

namespace pdm {
namespace {

using nlohmann::json;

json kinematicJson() {
  return json::parse(R"({
    "fileType": "pdm-scenario", "version": 1, "name": "k",
    "vehicle": "kinematic",
    "home": {"lat_deg": 0, "lon_deg": 0, "alt_amsl_m": 0},
    "waypoints": [
      {"id": 1, "x_m": 0, "y_m": 0, "z_m": 0, "reward": 0},
      {"id": 2, "x_m": 3, "y_m": 4, "z_m": 0, "reward": 5},
      {"id": 3, "x_m": 6, "y_m": 0, "z_m": 0, "reward": 0}
    ],
    "initial_route": [1, 3],
    "faults": [],
    "planning": {"distance": "EUC_2D", "budget": 12.5, "end_id": 3}
  })");
}

ScenarioLoadResult parseKinematic(const json& j) {
  return parseScenarioText(j.dump(), ".");
}

bool hasIssue(const ScenarioLoadResult& r, const std::string& path, const std::string& words = "") {
  for (const LoadIssue& i : r.issues)
    if (i.path == path && i.message.find(words) != std::string::npos) return true;
  return false;
}

std::string issuesText(const ScenarioLoadResult& r) {
  std::string out;
  for (const LoadIssue& i : r.issues) out += i.toString() + "\n";
  return out;
}

}  // namespace

TEST(KinematicScenario, ReadsTheKeysAndWritesThemBack) {
  const ScenarioLoadResult r = parseKinematic(kinematicJson());
  ASSERT_TRUE(r.ok()) << issuesText(r);
  const Scenario& s = *r.scenario;
  ASSERT_TRUE(s.kinematic.has_value());
  EXPECT_EQ(s.kinematic->distance, DistanceKind::Euc2d);
  EXPECT_EQ(s.kinematic->budget, 12.5);
  EXPECT_EQ(s.kinematic->end_id, 3);
  EXPECT_EQ(s.endId(), 3);
  const ScenarioLoadResult back = parseScenarioText(writeScenarioText(s), ".");
  ASSERT_TRUE(back.ok()) << issuesText(back);
  EXPECT_EQ(*back.scenario->kinematic, *s.kinematic);

  json inline_vehicle = kinematicJson();
  inline_vehicle["vehicle"] = {{"model", "kinematic"}};
  EXPECT_TRUE(parseKinematic(inline_vehicle).ok());
}

TEST(KinematicScenario, EndIdAndBudgetOnlyWithTheKinematicVehicle) {
  json j = kinematicJson();
  j["vehicle"] = "edge540";
  j["initial_route"] = {1, 1};
  const ScenarioLoadResult r = parseKinematic(j);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(hasIssue(r, "/planning/end_id", "only with the kinematic vehicle")) << issuesText(r);
  EXPECT_TRUE(hasIssue(r, "/planning/budget", "only with the kinematic vehicle")) << issuesText(r);
}

TEST(KinematicScenario, RefusesWhatAPointCannotHave) {
  json j = kinematicJson();
  j["faults"] = json::parse(R"([{"type": "motor_failure", "motor": 2, "efficiency": 0.4,
                                  "onset": {"leg": [1, 2], "fraction": 0.5}}])");
  j["environment"] = json::object();
  j["planning"]["distance"] = "MAN_2D";
  j["initial_route"] = {1, 2};
  const ScenarioLoadResult r = parseKinematic(j);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(hasIssue(r, "/environment", "not with the kinematic vehicle")) << issuesText(r);
  EXPECT_TRUE(hasIssue(r, "/faults", "must be empty")) << issuesText(r);
  EXPECT_TRUE(hasIssue(r, "/planning/distance", "unknown distance \"MAN_2D\"")) << issuesText(r);
  EXPECT_TRUE(hasIssue(r, "/initial_route/1", "ends at planning.end_id")) << issuesText(r);

  json missing = kinematicJson();
  missing["planning"].erase("budget");
  EXPECT_TRUE(hasIssue(parseKinematic(missing), "/planning/budget")) << issuesText(parseKinematic(missing));
  json undefined_end = kinematicJson();
  undefined_end["planning"]["end_id"] = 9;
  undefined_end["initial_route"] = {1, 9};
  EXPECT_TRUE(hasIssue(parseKinematic(undefined_end), "/planning/end_id", "not defined"));
}

TEST(KinematicScenario, ExplicitMatrixMustBeSquare) {
  json j = kinematicJson();
  j["planning"]["distance"] = {{"matrix", {{0, 1, 2}, {1, 0, 3}, {2, 3}}}};
  const ScenarioLoadResult r = parseKinematic(j);
  EXPECT_TRUE(hasIssue(r, "/planning/distance/matrix/2", "must hold 3 lengths")) << issuesText(r);
  j["planning"]["distance"] = {{"matrix", {{0, 1, 2}, {1, 0, 3}, {2, 3, 0}}}};
  const ScenarioLoadResult ok = parseKinematic(j);
  ASSERT_TRUE(ok.ok()) << issuesText(ok);
  EXPECT_EQ(ok.scenario->kinematic->distance, DistanceKind::Matrix);
  EXPECT_EQ(ok.scenario->kinematic->matrix[5], 3.0);
}

}  // namespace pdm
