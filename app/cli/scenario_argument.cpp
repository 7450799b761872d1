// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario_argument.h"

#include <charconv>
#include <iostream>

#include "io/scenario_io.h"

namespace pdm::cli {

std::optional<Scenario> loadScenarioOrReport(const std::string& path, const char* command) {
  ScenarioLoadResult r = loadScenarioFile(path);
  if (r.ok()) return std::move(r.scenario);
  for (const LoadIssue& issue : r.issues) std::cerr << "pdm " << command << ": " << path << ": " << issue.toString() << "\n";
  return std::nullopt;
}

std::optional<std::vector<int>> parseRouteList(const std::string& text, std::string* error) {
  std::vector<int> ids;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    int id = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), id);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size() || id <= 0) {
      if (error) *error = "route item '" + item + "' is not a positive waypoint id (expected a list like 4,5,8,1)";
      return std::nullopt;
    }
    ids.push_back(id);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return ids;
}

std::optional<std::string> routeProblem(const Scenario& scenario, const std::vector<int>& route) {
  for (std::size_t i = 0; i < route.size(); ++i) {
    const int id = route[i];
    if (scenario.findRallyPoint(id)) {
      if (i + 1 < route.size())
        return "rally point " + std::to_string(id) + " can only end the route (the aircraft lands there)";
      continue;
    }
    if (!scenario.findWaypoint(id))
      return "route names waypoint " + std::to_string(id) + ", which the scenario does not define";
  }
  if (route.empty() || (route.back() != 1 && !scenario.findRallyPoint(route.back())))
    return std::string("route must end at home (waypoint 1) or at a rally point");
  return std::nullopt;
}

}  // namespace pdm::cli
