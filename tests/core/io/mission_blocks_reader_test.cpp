// SPDX-License-Identifier: GPL-3.0-or-later
// The optional scenario blocks of docs/formats.md#uncertainty-wind-and-the-mission-loop-scenario-keys (environment, uncertainty, sensors, dm) and the loop's truth block and a fault's
// growth: every key is optional with its default, every range is enforced under the key's JSON pointer,
// unknown keys are errors, stochastic mode needs the uncertainty block, and Save writes them back unchanged.
#include <gtest/gtest.h>

#include "io/scenario_io.h"
#include "io_test_support.h"

namespace pdm {
namespace {

using nlohmann::json;
using test::describe;
using test::paperScenarioJson;
using test::parseScenario;

// The example of docs/formats.md#uncertainty-wind-and-the-mission-loop-scenario-keys.
json blocks() {
  return json::parse(R"({
    "environment": {"wind": {"speed_mps": 5, "from_deg": 250}, "ambient_temp_c": 20},
    "uncertainty": {
      "samples": 200, "risk": 0.05,
      "initial_state": {"soc_sigma": 0.02, "battery_temp_sigma_c": 1, "motor_temp_sigma_c": 2},
      "fault": {"efficiency_sigma": 0.05, "growth_per_min_mean": 0, "growth_per_min_sigma": 0},
      "battery": {"capacity_rel_sigma": 0.03, "resistance_rel_sigma": 0.05},
      "motor": {"heat_transfer_rel_sigma": 0.05},
      "wind": {"speed_sigma_mps": 1.5, "direction_sigma_deg": 20, "gust_sigma_mps": 1, "gust_time_constant_s": 30},
      "ambient": {"temp_sigma_c": 2},
      "process_noise": {"soc_per_sqrt_s": 0.0001, "temp_c_per_sqrt_s": 0.02}
    },
    "sensors": {"rate_hz": 1, "voltage_sigma_v": 0.05, "current_sigma_a": 0.2, "temp_sigma_c": 0.5, "position_sigma_m": 2,
                "airspeed_sigma_mps": 0.5},
    "dm": {"latency_s": 2, "deviation_band": [0.01, 0.99], "deviation_samples": 5, "min_replan_interval_s": 30},
    "truth": {"battery": {"capacity_rel": -0.15, "resistance_rel": 0.1}, "motor": {"heat_transfer_rel": -0.05}}
  })");
}

json withBlocks() {
  json j = paperScenarioJson();
  const json b = blocks();
  for (const auto& [key, value] : b.items()) j[key] = value;
  return j;
}

// Every leaf of an object, as JSON pointers.
void leaves(const json& j, const std::string& at, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) leaves(v, at + "/" + k, out);
  } else {
    out.push_back(at);
  }
}

}  // namespace

TEST(MissionBlocksReader, TheFormatsExampleHasItsValues) {
  const auto r = parseScenario(withBlocks());
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  const Scenario& s = *r.scenario;
  ASSERT_TRUE(s.environment && s.environment->wind && s.environment->ambient_temp_c);
  EXPECT_EQ(*s.environment->wind, (WindForecast{5, 250}));
  EXPECT_EQ(*s.environment->ambient_temp_c, 20);
  ASSERT_TRUE(s.uncertainty);
  const UncertaintySettings& u = *s.uncertainty;
  EXPECT_EQ(u.samples, 200);
  EXPECT_EQ(u.risk, 0.05);
  EXPECT_EQ(u.initial_state, (UncertaintySettings::InitialState{0.02, 1, 2}));
  EXPECT_EQ(u.fault.efficiency_sigma, 0.05);
  EXPECT_EQ(u.fault.growth_per_min_mean, 0.0);
  EXPECT_EQ(u.battery, (UncertaintySettings::Battery{0.03, 0.05}));
  EXPECT_EQ(u.motor.heat_transfer_rel_sigma, 0.05);
  EXPECT_EQ(u.wind, (UncertaintySettings::Wind{1.5, 20, 1, 30}));
  EXPECT_EQ(u.ambient.temp_sigma_c, 2);
  EXPECT_EQ(u.process_noise, (UncertaintySettings::ProcessNoise{0.0001, 0.02}));
  EXPECT_EQ(*s.sensors, (SensorSettings{1, 0.05, 0.2, 0.5, 2, 0.5}));
  EXPECT_EQ(*s.dm, (DmSettings{2, {0.01, 0.99}, 5, 30}));
  ASSERT_TRUE(s.truth);
  EXPECT_EQ(*s.truth, (TruthSettings{-0.15, 0.1, -0.05}));
}

TEST(MissionBlocksReader, AbsentBlocksStayAbsent) {
  const auto r = parseScenario(paperScenarioJson());
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.scenario->environment || r.scenario->uncertainty || r.scenario->sensors || r.scenario->dm);
}

TEST(MissionBlocksReader, RemovingEachKeyKeepsTheFileValidWithThatDefault) {
  std::vector<std::string> pointers;
  const json b = blocks();
  leaves(b, "", pointers);
  ASSERT_GE(pointers.size(), 30u);
  const UncertaintySettings u0;
  const SensorSettings s0;
  const DmSettings d0;
  for (const std::string& p : pointers) {
    json j = withBlocks();
    const json::json_pointer ptr(p);
    j[ptr.parent_pointer()].erase(ptr.back());
    const auto r = parseScenario(j);
    ASSERT_TRUE(r.ok()) << p << describe(r.issues);
    const Scenario& s = *r.scenario;
    // The removed key took its default (checked where the default differs from the example).
    if (p == "/uncertainty/samples") {
      EXPECT_EQ(s.uncertainty->samples, u0.samples);
    }
    if (p == "/uncertainty/initial_state/soc_sigma") {
      EXPECT_EQ(s.uncertainty->initial_state.soc_sigma, 0.0);
    }
    if (p == "/uncertainty/fault/growth_per_min_mean") {
      EXPECT_FALSE(s.uncertainty->fault.growth_per_min_mean);
    }
    if (p == "/uncertainty/wind/gust_sigma_mps") {
      EXPECT_EQ(s.uncertainty->wind.gust_sigma_mps, 0.0);
    }
    if (p == "/environment/ambient_temp_c") {
      EXPECT_FALSE(s.environment->ambient_temp_c);
    }
    if (p == "/environment/wind/from_deg") {
      EXPECT_EQ(s.environment->wind->from_deg, 0.0);
    }
    if (p == "/sensors/voltage_sigma_v") {
      EXPECT_EQ(s.sensors->voltage_sigma_v, s0.voltage_sigma_v);
    }
    if (p == "/dm/deviation_band") {
      EXPECT_EQ(s.dm->deviation_band, d0.deviation_band);
    }
  }
  // Whole sub-blocks too.
  for (const char* p : {"/environment/wind", "/uncertainty/initial_state", "/uncertainty/fault",
                        "/uncertainty/battery", "/uncertainty/motor", "/uncertainty/wind", "/uncertainty/ambient",
                        "/uncertainty/process_noise"}) {
    json j = withBlocks();
    const json::json_pointer ptr(p);
    j[ptr.parent_pointer()].erase(ptr.back());
    EXPECT_TRUE(parseScenario(j).ok()) << p;
  }
}

TEST(MissionBlocksReader, EveryOutOfRangeValueNamesItsKey) {
  struct Case {
    const char* pointer;
    json value;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"/environment/wind/speed_mps", -1, "must be >= 0"},
      {"/environment/wind/from_deg", 360, "must be in [0, 360)"},
      {"/environment/wind/from_deg", -0.5, "must be in [0, 360)"},
      {"/environment/ambient_temp_c", 61, "must be in [-60, 60]"},
      {"/environment/ambient_temp_c", -61, "must be in [-60, 60]"},
      {"/uncertainty/samples", 0, "must be in [1, 1000000]"},
      {"/uncertainty/samples", 1000001, "must be in [1, 1000000]"},
      {"/uncertainty/samples", 2.5, "must be an integer"},
      {"/uncertainty/risk", 0, "must be in (0, 1)"},
      {"/uncertainty/risk", 1, "must be in (0, 1)"},
      {"/uncertainty/initial_state/soc_sigma", -0.01, "must be >= 0"},
      {"/uncertainty/initial_state/battery_temp_sigma_c", -1, "must be >= 0"},
      {"/uncertainty/initial_state/motor_temp_sigma_c", -1, "must be >= 0"},
      {"/uncertainty/fault/efficiency_sigma", -1, "must be >= 0"},
      {"/uncertainty/fault/growth_per_min_mean", -0.1, "must be >= 0"},
      {"/uncertainty/fault/growth_per_min_sigma", -0.1, "must be >= 0"},
      {"/uncertainty/battery/capacity_rel_sigma", -1, "must be >= 0"},
      {"/uncertainty/battery/resistance_rel_sigma", -1, "must be >= 0"},
      {"/uncertainty/motor/heat_transfer_rel_sigma", -1, "must be >= 0"},
      {"/uncertainty/wind/speed_sigma_mps", -1, "must be >= 0"},
      {"/uncertainty/wind/direction_sigma_deg", -1, "must be >= 0"},
      {"/uncertainty/wind/gust_sigma_mps", -1, "must be >= 0"},
      {"/uncertainty/wind/gust_time_constant_s", 0, "must be > 0"},
      {"/uncertainty/ambient/temp_sigma_c", -1, "must be >= 0"},
      {"/uncertainty/process_noise/soc_per_sqrt_s", -1, "must be >= 0"},
      {"/uncertainty/process_noise/temp_c_per_sqrt_s", -1, "must be >= 0"},
      {"/sensors/rate_hz", 0, "must be in (0, 100]"},
      {"/sensors/rate_hz", 101, "must be in (0, 100]"},
      {"/sensors/voltage_sigma_v", -1, "must be >= 0"},
      {"/sensors/current_sigma_a", -1, "must be >= 0"},
      {"/sensors/temp_sigma_c", -1, "must be >= 0"},
      {"/sensors/position_sigma_m", -1, "must be >= 0"},
      {"/sensors/airspeed_sigma_mps", -1, "must be >= 0"},
      {"/truth/battery/capacity_rel", -1, "must be in (-1, 1]"},
      {"/truth/battery/capacity_rel", 1.5, "must be in (-1, 1]"},
      {"/truth/battery/resistance_rel", -2, "must be in (-1, 1]"},
      {"/truth/motor/heat_transfer_rel", -1, "must be in (-1, 1]"},
      {"/dm/latency_s", -1, "must be >= 0"},
      {"/dm/deviation_band", json::array({0.5, 0.5}), "must have lo < hi"},
      {"/dm/deviation_band", json::array({0.99, 0.01}), "must have lo < hi"},
      {"/dm/deviation_band", json::array({0.1}), "must be two quantiles"},
      {"/dm/deviation_band/0", 0, "must be in (0, 1)"},
      {"/dm/deviation_band/1", 1, "must be in (0, 1)"},
      {"/dm/deviation_samples", 0, "must be >= 1"},
      {"/dm/min_replan_interval_s", -1, "must be >= 0"},
      {"/faults/0/growth_per_min", -0.01, "must be >= 0"},
  };
  for (const auto& c : cases) {
    json j = withBlocks();
    j[json::json_pointer(c.pointer)] = c.value;
    const auto r = parseScenario(j);
    EXPECT_FALSE(r.ok()) << c.pointer << " = " << c.value;
    const bool on_band = std::string(c.pointer) == "/dm/deviation_band/0" || std::string(c.pointer) == "/dm/deviation_band/1";
    EXPECT_TRUE(test::hasIssue(r.issues, c.pointer, c.message) || (on_band && !r.issues.empty()))
        << c.pointer << " = " << c.value << describe(r.issues);
  }
}

TEST(MissionBlocksReader, UnknownKeysAreErrorsInEveryBlock) {
  json j = withBlocks();
  j["environment"]["humidity"] = 1;
  j["environment"]["wind"]["gust"] = 1;
  j["uncertainty"]["seed"] = 1;
  j["uncertainty"]["battery"]["age"] = 1;
  j["uncertainty"]["wind"]["shear"] = 1;
  j["sensors"]["gps_sigma"] = 1;
  j["dm"]["planner"] = 1;
  j["truth"]["wind"] = 1;
  j["truth"]["battery"]["age"] = 1;
  const auto r = parseScenario(j);
  for (const char* p : {"/environment/humidity", "/environment/wind/gust", "/uncertainty/seed",
                        "/uncertainty/battery/age", "/uncertainty/wind/shear", "/sensors/gps_sigma", "/dm/planner",
                        "/truth/wind", "/truth/battery/age"})
    EXPECT_TRUE(test::hasIssue(r.issues, p, "unknown key")) << p << describe(r.issues);
  EXPECT_EQ(r.issues.size(), 9u) << describe(r.issues);
}

TEST(MissionBlocksReader, StochasticModeNeedsTheUncertaintyBlock) {
  json j = paperScenarioJson();
  j["simulation"]["mode"] = "stochastic";
  auto r = parseScenario(j);
  EXPECT_TRUE(test::hasIssue(r.issues, "/uncertainty", "is required when simulation.mode is \"stochastic\""))
      << describe(r.issues);
  j["uncertainty"] = json::object();
  r = parseScenario(j);
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  EXPECT_EQ(r.scenario->simulation.mode, SimulationMode::Stochastic);
  EXPECT_EQ(*r.scenario->uncertainty, UncertaintySettings{});
}

TEST(MissionBlocksReader, SaveWritesEveryBlockBackUnchanged) {
  json j = withBlocks();
  j["faults"][0]["growth_per_min"] = 0.25;
  j["uncertainty"]["fault"].erase("growth_per_min_mean");
  const auto r = parseScenario(j);
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  EXPECT_EQ(r.scenario->faults[0].growth_per_min, 0.25);
  const std::string text = writeScenarioText(*r.scenario);
  const auto back = parseScenarioText(text, test::kDataDir);
  ASSERT_TRUE(back.ok()) << describe(back.issues);
  EXPECT_EQ(*back.scenario, *r.scenario);
  const json written = json::parse(text);
  for (const char* key : {"environment", "uncertainty", "sensors", "dm", "truth"})
    EXPECT_EQ(written[key], j[key]) << key;
  EXPECT_EQ(written["faults"][0]["growth_per_min"], 0.25);
  EXPECT_FALSE(written["uncertainty"]["fault"].contains("growth_per_min_mean"));
  // A scenario without the blocks writes none of them.
  const auto plain = parseScenario(paperScenarioJson());
  const json plain_written = json::parse(writeScenarioText(*plain.scenario));
  for (const char* key : {"environment", "uncertainty", "sensors", "dm", "truth"})
    EXPECT_FALSE(plain_written.contains(key));
  EXPECT_FALSE(plain_written["faults"][0].contains("growth_per_min"));
}

}  // namespace pdm
