// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Import of ground-station mission files (docs/formats.md#route-files-in-the-station-file-menu): a QGroundControl .plan or a QGC WPL 110
// .waypoints file becomes a home and waypoints in local metres relative to that home (io/geodesy.h), the
// start of a scenario. Problems name the JSON pointer (.plan) or the line (.waypoints) and never crash on
// hostile input; items that are not waypoints (take-off, land, return-to-launch, commands without a
// position, survey patterns) are skipped with a note. A .plan's `geoFence` (version 2) and `rallyPoints`
// (version 2, or 3 with a frame per point) come along in the local frame. Stateless functions, thread-safe.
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
  std::optional<double> airspeed_mps;  // set by a DO_CHANGE_SPEED before it
  std::string airspeed_source;         // where that DO_CHANGE_SPEED is
};

struct ImportedRallyPoint {
  LocalPoint position;
  std::string source;  // "/rallyPoints/points/0"
};

struct RouteImportOptions {
  bool strict = false;  // items that need terrain data are errors instead of notes
};

struct RouteImportResult {
  std::optional<GeoHome> home;
  std::vector<ImportedWaypoint> waypoints;
  std::optional<Geofence> geofence;  // a .plan's geoFence, when it holds a zone (margin 0)
  std::vector<ImportedRallyPoint> rally_points;
  std::vector<LoadIssue> issues;  // errors; path "line N" (.waypoints) or a JSON pointer (.plan)
  std::vector<LoadIssue> notes;   // items skipped on purpose
  [[nodiscard]] bool ok() const { return issues.empty() && home.has_value(); }
};

[[nodiscard]] RouteImportResult parsePlanText(std::string_view text, const RouteImportOptions& options = {});
[[nodiscard]] RouteImportResult parseWaypointsText(std::string_view text,
                                                   const RouteImportOptions& options = {});
// By extension: .plan or .waypoints (any other is an issue). Files over 16 MiB are refused.
[[nodiscard]] RouteImportResult importRouteFile(const std::filesystem::path& path,
                                                const RouteImportOptions& options = {});

struct ScenarioFromImportOptions {
  std::string name;  // the scenario's name
  std::string vehicle_ref = "edge540";
  VehicleParams vehicle;  // resolved parameters of vehicle_ref (airspeed and bank defaults)
  double reward = 10.0;   // of every imported waypoint; home gets 0
};

// Home becomes waypoint 1 (name "Home"), the imported waypoints 2..n+1 in file order (named "WP <sequence>"),
// the initial route 1, 2, ..., n+1, 1; positions rounded to 0.1 mm; no faults, default simulation and
// planning settings. A waypoint's airspeed is the one a DO_CHANGE_SPEED set before it when the vehicle can
// fly it there (above stall, below twice cruise), else the vehicle's default with a note in *notes. The
// geofence as read; rally points get the ids 100 k + 1, 100 k + 2, ... above every waypoint id (101, ...
// for up to 99 waypoints), named "Rally N".
// Requires result.ok().
[[nodiscard]] Scenario scenarioFromImport(const RouteImportResult& result,
                                          const ScenarioFromImportOptions& options,
                                          std::vector<LoadIssue>* notes = nullptr);

}  // namespace pdm
