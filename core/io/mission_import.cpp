// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/mission_import.h"

#include <charconv>

#include "io/bundled_vehicles.h"
#include "io/scenario_io.h"

namespace pdm {
namespace {

// "/waypoints/3/..." of the imported scenario -> where that waypoint came from in the mission file, so a
// problem found in the scenario points the user at the line or item to fix.
std::string origin(const std::string& json_path, const RouteImportResult& imported) {
  constexpr std::string_view kPrefix = "/waypoints/";
  if (json_path.rfind(kPrefix, 0) != 0) return "";
  std::size_t index = 0;
  const char* first = json_path.data() + kPrefix.size();
  const auto [end, ec] = std::from_chars(first, json_path.data() + json_path.size(), index);
  if (ec != std::errc() || end == first) return "";
  if (index == 0) return " (home)";
  if (index - 1 < imported.waypoints.size())
    return " (waypoint " + std::to_string(index + 1) + ", from " + imported.waypoints[index - 1].source + ")";
  return "";
}

}  // namespace

std::vector<std::string> MissionImportResult::problems() const {
  std::vector<std::string> out;
  for (const LoadIssue& issue : file.issues) out.push_back(issue.toString());
  if (!file.ok() && file.issues.empty()) out.push_back("the file has no home position");
  if (!vehicle_problem.empty()) out.push_back(vehicle_problem);
  out.insert(out.end(), scenario_problems.begin(), scenario_problems.end());
  return out;
}

MissionImportResult importMissionFile(const std::filesystem::path& path,
                                      const MissionImportOptions& options) {
  MissionImportResult result;
  RouteImportOptions read;
  read.strict = options.strict;
  result.file = importRouteFile(path, read);
  if (!result.file.ok()) return result;
  const VehicleLoadResult vehicle = loadBundledVehicle(options.vehicle);
  if (!vehicle.ok()) {
    std::string names;
    for (const std::string& n : bundledVehicleNames()) names += (names.empty() ? "" : ", ") + n;
    result.vehicle_problem = "unknown vehicle '" + options.vehicle + "' (bundled vehicles: " + names + ")";
    return result;
  }

  ScenarioFromImportOptions from;
  from.name = options.name.empty() ? "Imported from " + path.filename().string() : options.name;
  from.vehicle_ref = options.vehicle;
  from.vehicle = *vehicle.vehicle;
  from.reward = options.reward;
  Scenario scenario = scenarioFromImport(result.file, from, &result.file.notes);

  // Written and read back: the imported scenario obeys exactly the loader's rules.
  const ScenarioLoadResult check = parseScenarioText(writeScenarioText(scenario), options.scenario_dir);
  for (const LoadIssue& issue : check.issues)
    result.scenario_problems.push_back(issue.toString() + origin(issue.path, result.file));
  if (check.ok())
    result.scenario = std::move(scenario);
  else if (result.scenario_problems.empty())
    result.scenario_problems.push_back("the imported scenario does not load");
  return result;
}

}  // namespace pdm
