// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A scenario made from a ground-station mission file, as `pdm import` and the station's File > Import
// mission do it: read the .plan / .waypoints (io/route_import.h), resolve the bundled vehicle, build the
// scenario (scenarioFromImport) and check it against every rule of the scenario loader, so an imported
// mission that the loader would refuse (airspeed below stall at an altitude, ranges) is refused here with
// the file line or key each problem came from. Stateless functions, thread-safe.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/route_import.h"
#include "mission/scenario.h"

namespace pdm {

struct MissionImportOptions {
  std::string name;                 // the scenario's name; "" = "Imported from FILENAME"
  std::string vehicle = "edge540";  // a bundled vehicle
  double reward = 10.0;             // of every imported waypoint; home gets 0
  // Where the scenario would be saved (relative vehicle paths resolve from here); "" = the current directory.
  std::filesystem::path scenario_dir;
  bool strict = false;  // items that need terrain data are problems instead of notes
};

struct MissionImportResult {
  RouteImportResult file;       // the mission file as read: its issues (line or key) and notes
  std::string vehicle_problem;  // "unknown vehicle 'x' (bundled vehicles: ...)", or ""
  // Rules of the scenario loader the imported scenario breaks, each "PATH: RULE (waypoint N, from line M)".
  std::vector<std::string> scenario_problems;
  std::optional<Scenario> scenario;  // set exactly when there is no problem of any kind

  [[nodiscard]] bool ok() const { return scenario.has_value(); }
  // Every problem in the order above, one line each (for a dialog).
  [[nodiscard]] std::vector<std::string> problems() const;
};

[[nodiscard]] MissionImportResult importMissionFile(const std::filesystem::path& path,
                                                    const MissionImportOptions& options);

}  // namespace pdm
