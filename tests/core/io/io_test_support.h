// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers of the file-format tests: the bundled documents as JSON to mutate, and issue lookups that print
// every issue when an expectation fails.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/bundled_vehicles.h"
#include "io/load_issue.h"
#include "io/scenario_io.h"

namespace pdm::test {

inline const std::filesystem::path kSourceDir = PDM_SOURCE_DIR;
inline const std::filesystem::path kDataDir = std::filesystem::path(PDM_TEST_DATA_DIR) / "io";

inline std::string fileText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline nlohmann::json paperScenarioJson(int waypoints = 10) {
  const std::string name =
      "paper-" + std::string(waypoints < 10 ? "0" : "") + std::to_string(waypoints) + "wp.json";
  return nlohmann::json::parse(fileText(kSourceDir / "scenarios" / name));
}

inline nlohmann::json edge540Json() {
  for (const auto& [name, text] : bundledVehicleTexts())
    if (name == "edge540") return nlohmann::json::parse(text);
  ADD_FAILURE() << "edge540 is not bundled";
  return {};
}

// Scenario JSON as text, loaded with the test data directory as the base of vehicle paths.
inline ScenarioLoadResult parseScenario(const nlohmann::json& j) {
  return parseScenarioText(j.dump(), kDataDir);
}

inline std::string describe(const std::vector<LoadIssue>& issues) {
  std::string s;
  for (const auto& i : issues) s += "\n  " + i.toString();
  return s.empty() ? "\n  (no issues)" : s;
}

inline bool hasIssue(const std::vector<LoadIssue>& issues, const std::string& path,
                     const std::string& text = "") {
  for (const auto& i : issues)
    if (i.path == path && i.message.find(text) != std::string::npos) return true;
  return false;
}

// Expect an issue at path whose message contains text.
#define EXPECT_ISSUE(issues, path, text)                 \
  EXPECT_TRUE(::pdm::test::hasIssue(issues, path, text)) \
      << "expected " << (path) << ": ..." << (text) << "..." << ::pdm::test::describe(issues)

}  // namespace pdm::test
