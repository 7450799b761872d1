// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Route export shared by `pdm export` and `pdm plan --export` (docs/formats.md): the format from a
// flag or the file's extension, the simulator's predictions at each waypoint, a warning on stderr when the
// route is predicted to fail (it is still written), and the file itself. Messages start "pdm COMMAND: ".
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "io/route_export.h"
#include "mission/replanning_problem.h"

namespace pdm::cli {

struct RouteExportRequest {
  std::string path;    // the file to write
  std::string format;  // plan | waypoints | kml | geojson | csv; "" = from the extension
  bool land = false;
  std::string firmware = "ardupilot";  // or "px4"
  double cruise_speed_mps = 0.0;       // <= 0: the vehicle's
};

// The options of a valid request; nullopt after printing why (unknown format or firmware, an extension
// that names no format).
std::optional<RouteExportOptions> exportOptionsOrReport(const RouteExportRequest& request,
                                                        const char* command);

// Predicts `route` from the problem's start, warns when it fails, writes the file and prints one line on
// `report`. Returns kExitOk, or kExitBadInput when the file cannot be written.
int exportRoute(const ReplanningProblem& problem, const std::vector<int>& route,
                const RouteExportOptions& options, const std::string& path, const char* command,
                std::ostream& report);

}  // namespace pdm::cli
