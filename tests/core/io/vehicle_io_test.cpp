// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/vehicle_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/bundled_vehicles.h"
#include "io/vehicle_param_table.h"
#include "io_test_support.h"

namespace pdm {
namespace {

using nlohmann::json;
using test::describe;
using test::edge540Json;

VehicleLoadResult parseVehicle(const json& j) {
  return parseVehicleText(j.dump());
}

TEST(VehicleIo, EveryBundledVehicleLoads) {
  ASSERT_FALSE(bundledVehicleTexts().empty());
  for (const auto& name : bundledVehicleNames()) {
    const auto r = loadBundledVehicle(name);
    EXPECT_TRUE(r.ok()) << name << describe(r.issues);
    ASSERT_TRUE(bundledVehicle(name).has_value()) << name;
    EXPECT_EQ(bundledVehicle(name)->name, name) << "a bundled vehicle's name is its file name";
  }
}

TEST(VehicleIo, BundledNamesIncludeEdge540AndUnknownNamesGiveNothing) {
  const auto names = bundledVehicleNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "edge540"), names.end());
  EXPECT_FALSE(bundledVehicle("no-such-vehicle").has_value());
  EXPECT_FALSE(loadBundledVehicle("no-such-vehicle").issues.empty());
}

TEST(VehicleIo, Edge540ValuesAndProvenanceComeFromTheFile) {
  const json j = edge540Json();
  const auto v = bundledVehicle("edge540");
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->mass_kg, j["parameters"]["mass_kg"]["value"].get<double>());
  EXPECT_EQ(v->cells_series, j["parameters"]["cells_series"]["value"].get<int>());
  EXPECT_EQ(v->cell.qMax, j["battery_cell"]["qMax"]["value"].get<double>());
  EXPECT_EQ(v->cell.Rcp1, j["battery_cell"]["Rcp1"]["value"].get<double>());
  EXPECT_EQ(v->description, j["description"].get<std::string>());
  EXPECT_EQ(v->parameter_sources.at("mass_kg"), j["parameters"]["mass_kg"]["source"].get<std::string>());
  EXPECT_EQ(v->parameter_sources.at(kBatteryCellSourceKey), j["battery_cell"]["source"].get<std::string>());
  EXPECT_EQ(v->profile_drag.alphaDeg().size(), j["profile_drag"]["alpha_deg"].size());
  EXPECT_EQ(v->profile_drag.values().size(), j["profile_drag"]["reynolds"].size());
  EXPECT_EQ(v->profile_drag.source(), j["profile_drag"]["source"].get<std::string>());
}

TEST(VehicleIo, TheParameterTableMatchesTheBundledFile) {
  const json j = edge540Json();
  std::size_t required = 0;
  for (const auto& spec : vehicleParamSpecs()) required += spec.optional ? 0 : 1;
  EXPECT_EQ(j["parameters"].size(), required);
  for (const auto& spec : vehicleParamSpecs()) {
    if (spec.optional) continue;  // cells_parallel: edge540 derives it from pack_charge_c
    ASSERT_TRUE(j["parameters"].contains(spec.name)) << spec.name;
    EXPECT_EQ(j["parameters"][std::string(spec.name)]["unit"], spec.unit) << spec.name;
    EXPECT_NE(spec.real == nullptr, spec.integer == nullptr) << spec.name;
  }
  EXPECT_EQ(j["battery_cell"].size(), cellParamSpecs().size() + 1);  // + "source"
}

TEST(VehicleIo, RemovingAnyTopLevelKeyOtherThanDescriptionIsAnError) {
  const json valid = edge540Json();
  for (const auto& [key, value] : valid.items()) {
    json j = valid;
    j.erase(key);
    const auto r = parseVehicle(j);
    if (key == "description") {
      EXPECT_TRUE(r.ok()) << describe(r.issues);
      EXPECT_EQ(r.vehicle->description, "");
    } else {
      EXPECT_FALSE(r.ok()) << key;
      EXPECT_ISSUE(r.issues, "/" + key, "required key missing");
      EXPECT_EQ(r.issues.size(), 1u) << key << describe(r.issues);
    }
  }
}

TEST(VehicleIo, RemovingAnyParameterNamesIt) {
  const json valid = edge540Json();
  for (const auto& [name, entry] : valid["parameters"].items()) {
    json j = valid;
    j["parameters"].erase(name);
    const auto r = parseVehicle(j);
    EXPECT_FALSE(r.ok()) << name;
    EXPECT_ISSUE(r.issues, "/parameters/" + name, "required key missing");
    EXPECT_EQ(r.issues.size(), 1u) << describe(r.issues);
    for (const auto& [field, v] : entry.items()) {
      json k = valid;
      k["parameters"][name].erase(field);
      EXPECT_ISSUE(parseVehicle(k).issues, "/parameters/" + name + "/" + field, "required key missing");
    }
  }
}

TEST(VehicleIo, RemovingAnyBatteryCellOrProfileDragKeyNamesIt) {
  const json valid = edge540Json();
  for (const char* section : {"battery_cell", "profile_drag"}) {
    for (const auto& [name, entry] : valid[section].items()) {
      json j = valid;
      j[section].erase(name);
      const auto r = parseVehicle(j);
      EXPECT_ISSUE(r.issues, "/" + std::string(section) + "/" + name, "required key missing");
      EXPECT_EQ(r.issues.size(), 1u) << describe(r.issues);
      if (!entry.is_object()) continue;
      for (const auto& [field, v] : entry.items()) {
        json k = valid;
        k[section][name].erase(field);
        EXPECT_ISSUE(parseVehicle(k).issues, "/" + std::string(section) + "/" + name + "/" + field,
                     "required key missing");
      }
    }
  }
}

TEST(VehicleIo, UnitsAreCheckedAgainstTheTable) {
  const json valid = edge540Json();
  for (const auto& spec : vehicleParamSpecs()) {
    json j = valid;
    j["parameters"][std::string(spec.name)]["unit"] = "furlong";
    const auto r = parseVehicle(j);
    EXPECT_ISSUE(r.issues, "/parameters/" + std::string(spec.name) + "/unit",
                 "must be \"" + std::string(spec.unit) + "\" (found \"furlong\")");
  }
  for (const auto& spec : cellParamSpecs()) {
    json j = valid;
    j["battery_cell"][std::string(spec.name)]["unit"] = "mAh";
    EXPECT_ISSUE(parseVehicle(j).issues, "/battery_cell/" + std::string(spec.name) + "/unit", "must be \"");
  }
}

// A value just outside each finite end of the parameter's range.
std::vector<double> outsideValues(const ValueRange& r) {
  std::vector<double> out;
  if (std::isfinite(r.lo)) out.push_back(r.lo_open ? r.lo : r.lo - 0.5);
  if (std::isfinite(r.hi)) out.push_back(r.hi_open ? r.hi : r.hi + 0.5);
  return out;
}

TEST(VehicleIo, EveryOutOfRangeParameterIsAnError) {
  const json valid = edge540Json();
  int checked = 0;
  for (const auto& spec : vehicleParamSpecs()) {
    for (double bad : outsideValues(spec.range)) {
      json j = valid;
      j["parameters"][std::string(spec.name)]["value"] = spec.integer ? json(std::llround(bad)) : json(bad);
      if (spec.integer && spec.range.contains(static_cast<double>(std::llround(bad)))) continue;
      const auto r = parseVehicle(j);
      EXPECT_ISSUE(r.issues, "/parameters/" + std::string(spec.name) + "/value", spec.range.describe());
      ++checked;
    }
  }
  for (const auto& spec : cellParamSpecs()) {
    for (double bad : outsideValues(spec.range)) {
      json j = valid;
      j["battery_cell"][std::string(spec.name)]["value"] = bad;
      EXPECT_ISSUE(parseVehicle(j).issues, "/battery_cell/" + std::string(spec.name) + "/value",
                   spec.range.describe());
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
}

TEST(VehicleIo, SpecificRangeRules) {
  const json valid = edge540Json();
  const auto issueFor = [&](const char* name, json value) {
    json j = valid;
    j["parameters"][name]["value"] = value;
    return parseVehicle(j).issues;
  };
  EXPECT_ISSUE(issueFor("mass_kg", 0), "/parameters/mass_kg/value", "must be > 0");
  EXPECT_ISSUE(issueFor("eta_m_nominal", 1.01), "/parameters/eta_m_nominal/value", "must be in (0, 1]");
  EXPECT_ISSUE(issueFor("eta_p_max", 0), "/parameters/eta_p_max/value", "must be in (0, 1]");
  EXPECT_ISSUE(issueFor("wing_area_m2", -1), "/parameters/wing_area_m2/value", "must be > 0");
  EXPECT_ISSUE(issueFor("cells_series", 0), "/parameters/cells_series/value", "must be in [1, 1000]");
  EXPECT_ISSUE(issueFor("cells_series", 2.5), "/parameters/cells_series/value", "must be an integer");
  EXPECT_ISSUE(issueFor("cells_series", 10.0), "/parameters/cells_series/value", "must be an integer");
  EXPECT_ISSUE(issueFor("initial_soc", 1.5), "/parameters/initial_soc/value", "must be in (0, 1]");
  EXPECT_ISSUE(issueFor("ambient_temp_c", -300), "/parameters/ambient_temp_c/value", "must be in (-273.15");
  EXPECT_ISSUE(issueFor("mass_kg", "15"), "/parameters/mass_kg/value", "must be a number (found string)");
  EXPECT_TRUE(issueFor("eta_m_nominal", 1.0).empty());
  EXPECT_TRUE(issueFor("cells_series", 1).empty());
}

TEST(VehicleIo, WrongTypesAreErrors) {
  const json valid = edge540Json();
  json j = valid;
  j["name"] = 5;
  j["parameters"]["wing_span_m"] = 2.54;
  j["battery_cell"]["source"] = json::array();
  j["profile_drag"]["alpha_deg"] = "0..14";
  const auto r = parseVehicle(j);
  EXPECT_ISSUE(r.issues, "/name", "must be a string (found number)");
  EXPECT_ISSUE(r.issues, "/parameters/wing_span_m", "must be an object (found number)");
  EXPECT_ISSUE(r.issues, "/battery_cell/source", "must be a string (found array)");
  EXPECT_ISSUE(r.issues, "/profile_drag/alpha_deg", "must be an array (found string)");
  EXPECT_EQ(r.issues.size(), 4u) << describe(r.issues);
  EXPECT_ISSUE(parseVehicle(json::array()).issues, "", "must be an object (found array)");
}

TEST(VehicleIo, UnknownKeysAreErrorsButXKeysAreAccepted) {
  json j = edge540Json();
  j["colour"] = "red";
  j["parameters"]["mass"] = {{"value", 1}, {"unit", "kg"}, {"source", ""}};
  j["parameters"]["mass_kg"]["tolerance"] = 0.1;
  j["battery_cell"]["qmax"] = {{"value", 1}, {"unit", "C"}};
  j["profile_drag"]["mach"] = json::array();
  auto r = parseVehicle(j);
  EXPECT_ISSUE(r.issues, "/colour", "unknown key");
  EXPECT_ISSUE(r.issues, "/parameters/mass", "unknown key");
  EXPECT_ISSUE(r.issues, "/parameters/mass_kg/tolerance", "unknown key");
  EXPECT_ISSUE(r.issues, "/battery_cell/qmax", "unknown key");
  EXPECT_ISSUE(r.issues, "/profile_drag/mach", "unknown key");
  EXPECT_EQ(r.issues.size(), 5u) << describe(r.issues);

  json x = edge540Json();
  x["x-colour"] = "red";
  x["parameters"]["x-mass_margin_kg"] = {{"value", 1}};
  x["parameters"]["mass_kg"]["x-checked"] = true;
  x["profile_drag"]["x-note"] = "wind tunnel";
  r = parseVehicle(x);
  EXPECT_TRUE(r.ok()) << describe(r.issues);
}

TEST(VehicleIo, NonFiniteNumbersAreErrors) {
  // A document text cannot hold NaN (a parse error, see JsonDocument tests); JSON built in code can.
  json j = edge540Json();
  j["parameters"]["mass_kg"]["value"] = std::numeric_limits<double>::quiet_NaN();
  j["battery_cell"]["Rs"]["value"] = std::numeric_limits<double>::infinity();
  j["profile_drag"]["cd"][0][0] = -std::numeric_limits<double>::infinity();
  j["x-extra"] = {{"nan", std::numeric_limits<double>::quiet_NaN()}};
  const auto r = parseVehicleJson(j, "");
  EXPECT_ISSUE(r.issues, "/parameters/mass_kg/value", "must be finite");
  EXPECT_ISSUE(r.issues, "/battery_cell/Rs/value", "must be finite");
  EXPECT_ISSUE(r.issues, "/profile_drag/cd/0/0", "must be finite");
  EXPECT_ISSUE(r.issues, "/x-extra/nan", "must be finite");
  const std::string text = test::fileText(test::kDataDir / "vehicles" / "test_uav.json");
  const auto pos = text.find("\"value\": 15,");
  ASSERT_NE(pos, std::string::npos);
  const auto overflow = parseVehicleText(text.substr(0, pos) + "\"value\": 1e999," + text.substr(pos + 12));
  ASSERT_EQ(overflow.issues.size(), 1u);
  EXPECT_NE(overflow.issues[0].message.find("number out of range at byte " + std::to_string(pos + 9)),
            std::string::npos)
      << overflow.issues[0].message;
}

TEST(VehicleIo, ProfileDragTableMustBeValid) {
  const json valid = edge540Json();
  json j = valid;
  j["profile_drag"]["alpha_deg"][2] = 1;
  EXPECT_ISSUE(parseVehicle(j).issues, "/profile_drag", "alpha_deg is not strictly increasing at index 2");
  j = valid;
  j["profile_drag"]["cd"][1].erase(0);
  EXPECT_ISSUE(parseVehicle(j).issues, "/profile_drag", "cd row 1 has");
  j = valid;
  j["profile_drag"]["cd"].erase(0);
  EXPECT_ISSUE(parseVehicle(j).issues, "/profile_drag", "rows");
  j = valid;
  j["profile_drag"]["cd"][1][2] = -0.01;
  EXPECT_ISSUE(parseVehicle(j).issues, "/profile_drag/cd/1/2", "must be >= 0");
  j = valid;
  j["profile_drag"]["cd"][3] = 0.01;
  EXPECT_ISSUE(parseVehicle(j).issues, "/profile_drag/cd/3", "must be an array");
  j = valid;
  j["profile_drag"]["reynolds"][0] = 0;
  EXPECT_ISSUE(parseVehicle(j).issues, "/profile_drag/reynolds/0", "must be > 0");
  j = valid;
  j["profile_drag"]["alpha_deg"] = json::array();
  EXPECT_ISSUE(parseVehicle(j).issues, "/profile_drag", "alpha_deg is empty");
}

TEST(VehicleIo, FileTypeAndVersionAreChecked) {
  json j = edge540Json();
  j["version"] = 3;
  auto r = parseVehicle(j);
  ASSERT_EQ(r.issues.size(), 1u) << describe(r.issues);
  EXPECT_EQ(r.issues[0].toString(), "/version: version 3 is newer than this program supports (1)");
  j = edge540Json();
  j["fileType"] = "pdm-scenario";
  r = parseVehicle(j);
  ASSERT_EQ(r.issues.size(), 1u) << describe(r.issues);
  EXPECT_EQ(r.issues[0].toString(), "/fileType: must be \"pdm-vehicle\" (found \"pdm-scenario\")");
}

TEST(VehicleIo, InlineObjectsNeedNoHeaderAndReportPathsUnderThePrefix) {
  json j = edge540Json();
  j.erase("fileType");
  j.erase("version");
  EXPECT_TRUE(parseVehicleJson(j, "/vehicle").ok());
  j["parameters"]["mass_kg"]["value"] = -1;
  const auto r = parseVehicleJson(j, "/vehicle");
  ASSERT_EQ(r.issues.size(), 1u);
  EXPECT_EQ(r.issues[0].toString(), "/vehicle/parameters/mass_kg/value: must be > 0");
  EXPECT_FALSE(r.vehicle.has_value());
}

TEST(VehicleIo, AllProblemsAreReportedAtOnce) {
  json j = edge540Json();
  j["parameters"]["mass_kg"]["value"] = 0;
  j["parameters"]["eta_t"]["unit"] = "%";
  j["parameters"].erase("cl_max");
  j["battery_cell"]["VEOD"]["value"] = -3;
  j["profile_drag"]["reynolds"][1] = 100;
  j["name"] = "";
  const auto r = parseVehicle(j);
  EXPECT_EQ(r.issues.size(), 6u) << describe(r.issues);
  EXPECT_ISSUE(r.issues, "/name", "must not be empty");
  EXPECT_ISSUE(r.issues, "/profile_drag", "reynolds is not strictly increasing");
}

TEST(VehicleIo, RoundTripIsExact) {
  for (const auto& name : bundledVehicleNames()) {
    const auto v = bundledVehicle(name);
    ASSERT_TRUE(v.has_value());
    const std::string text = writeVehicleText(*v);
    const auto back = parseVehicleText(text);
    ASSERT_TRUE(back.ok()) << describe(back.issues);
    EXPECT_EQ(*back.vehicle, *v);
    EXPECT_EQ(writeVehicleText(*back.vehicle), text) << "writer output is stable";
  }
}

TEST(VehicleIo, RoundTripKeepsEveryParameterOfTheTable) {
  VehicleParams v = *bundledVehicle("edge540");
  int i = 0;
  for (const auto& spec : vehicleParamSpecs()) {
    ++i;
    if (spec.real)
      v.*spec.real *= 1.0 - 1e-3 * i;  // distinct values, all still in range
    else
      v.*spec.integer += i;
  }
  for (const auto& spec : cellParamSpecs()) v.cell.*spec.member *= 1.0 + 1e-4 * ++i;
  v.parameter_sources["mass_kg"] = "weighed \"twice\"\n on the bench";
  v.description = "Ünïcode description";
  const auto back = parseVehicleText(writeVehicleText(v));
  ASSERT_TRUE(back.ok()) << describe(back.issues);
  EXPECT_EQ(*back.vehicle, v);
  for (const auto& spec : vehicleParamSpecs())
    if (spec.real) {
      EXPECT_EQ((*back.vehicle).*spec.real, v.*spec.real) << spec.name;
    }
}

TEST(VehicleIo, WriterGivesEveryParameterWithValueUnitAndSource) {
  const auto v = *bundledVehicle("edge540");
  const json j = json::parse(writeVehicleText(v));
  EXPECT_EQ(j["fileType"], "pdm-vehicle");
  EXPECT_EQ(j["version"], 1);
  for (const auto& spec : vehicleParamSpecs()) {
    if (spec.optional) continue;  // written only when set (cells_parallel)
    const auto& e = j["parameters"][std::string(spec.name)];
    EXPECT_TRUE(e.contains("value") && e.contains("unit") && e.contains("source")) << spec.name;
    EXPECT_EQ(e["unit"], spec.unit);
  }
  EXPECT_EQ(j["parameters"]["mass_kg"]["source"], v.parameter_sources.at("mass_kg"));
}

TEST(VehicleIo, LoadsAVehicleFile) {
  const auto r = loadVehicleFile(test::kDataDir / "vehicles" / "test_uav.json");
  ASSERT_TRUE(r.ok()) << describe(r.issues);
  EXPECT_EQ(r.vehicle->name, "test-uav");
  const auto missing = loadVehicleFile(test::kDataDir / "vehicles" / "missing.json");
  ASSERT_EQ(missing.issues.size(), 1u);
  EXPECT_NE(missing.issues[0].message.find("no such file"), std::string::npos);
}

}  // namespace
}  // namespace pdm
