// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the API suites share: the repository's scenarios, and the pdm binary's stdout as JSON for comparing a
// report with its command-line twin (wall-clock keys removed from both).
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "pdm/pdm.h"

namespace pdm::api::test {

inline std::string scenarioPath(const std::string& name) {
  return std::string(PDM_SOURCE_DIR) + "/scenarios/" + name;
}

inline Scenario scenario(const std::string& name) {
  return loadScenario(scenarioPath(name));
}

// Runs `pdm ARGS` and parses its stdout; the exit code is not checked (1 still prints the JSON).
inline nlohmann::json pdmJson(const std::string& args) {
  const std::string cmd = std::string("\"") + PDM_BINARY + "\" " + args + " 2>/dev/null";
  std::string out;
  if (FILE* pipe = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
    ::pclose(pipe);
  }
  return nlohmann::json::parse(out);
}

// The wall-clock values, which differ from run to run, removed (at the top and in "replans").
inline nlohmann::json withoutWallTime(nlohmann::json j) {
  j.erase("wall_s");
  if (j.contains("replans"))
    for (auto& r : j["replans"]) r.erase("planner_wall_s");
  return j;
}

}  // namespace pdm::api::test
