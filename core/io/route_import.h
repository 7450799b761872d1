// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Import of ground-station mission files (FORMATS.md section 2): a QGroundControl .plan or a QGC WPL 110
// .waypoints file becomes a home and waypoints in local metres relative to that home (io/geodesy.h), the
// start of a scenario. Problems name the JSON pointer (.plan) or the line (.waypoints) and never crash on
// hostile input; items that are not waypoints (take-off, land, return-to-launch, commands without a
// position, survey patterns) are skipped with a note. Stateless functions, thread-safe.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/geodesy.h"
#include "io/load_issue.h"
#include "mission/scenario.h"
#include "model/vehicle_params.h"

namespace pdm {

struct ImportedWaypoint {
  LocalPoint position;  // metres relative to the file's home: x east, y north, z up
  int sequence = 0;     // the item's mission sequence number (home is 0)
  std::string source;   // "line 4" or "/mission/items/2", for messages
};

struct RouteImportResult {
  std::optional<GeoHome> home;
  std::vector<ImportedWaypoint> waypoints;
  std::vector<LoadIssue> issues;  // errors; path "line N" (.waypoints) or a JSON pointer (.plan)
  std::vector<LoadIssue> notes;   // items skipped on purpose
  [[nodiscard]] bool ok() const { return issues.empty() && home.has_value(); }
};

[[nodiscard]] RouteImportResult parsePlanText(std::string_view text);
[[nodiscard]] RouteImportResult parseWaypointsText(std::string_view text);
// By extension: .plan or .waypoints (any other is an issue). Files over 16 MiB are refused.
[[nodiscard]] RouteImportResult importRouteFile(const std::filesystem::path& path);

struct ScenarioFromImportOptions {
  std::string name;  // the scenario's name
  std::string vehicle_ref = "edge540";
  VehicleParams vehicle;  // resolved parameters of vehicle_ref (airspeed and bank defaults)
  double reward = 10.0;   // of every imported waypoint; home gets 0
};

// Home becomes waypoint 1 (name "Home"), the imported waypoints 2..n+1 in file order (named "WP <sequence>"),
// the initial route 1, 2, ..., n+1, 1; positions rounded to 0.1 mm; no faults, default simulation and
// planning settings.
// Requires result.ok().
[[nodiscard]] Scenario scenarioFromImport(const RouteImportResult& result,
                                          const ScenarioFromImportOptions& options);

}  // namespace pdm
