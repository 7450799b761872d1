// SPDX-License-Identifier: GPL-3.0-or-later
#include "route_export_argument.h"

#include <iostream>

#include "command_context.h"
#include "io/number_text.h"
#include "io/predicted_route_export.h"

namespace pdm::cli {
namespace {}  // namespace

std::optional<RouteExportOptions> exportOptionsOrReport(const RouteExportRequest& request,
                                                        const char* command) {
  RouteExportOptions o;
  if (!request.format.empty()) {
    const auto f = routeFormatFromName(request.format);
    if (!f) {
      std::cerr << "pdm " << command << ": --format: unknown format '" << request.format
                << "' (expected plan, waypoints, kml, geojson or csv)\n";
      return std::nullopt;
    }
    o.format = *f;
  } else {
    const auto f = formatFromPath(request.path);
    if (!f) {
      std::cerr << "pdm " << command << ": " << request.path
                << ": cannot tell the format from the extension '"
                << std::filesystem::path(request.path).extension().string()
                << "' (use .plan, .waypoints, .kml, .geojson or .csv, or give --format)\n";
      return std::nullopt;
    }
    o.format = *f;
  }
  if (const auto firmware = firmwareFromName(request.firmware)) {
    o.firmware = *firmware;
  } else {
    std::cerr << "pdm " << command << ": --firmware: unknown firmware '" << request.firmware
              << "' (expected ardupilot or px4)\n";
    return std::nullopt;
  }
  o.land = request.land;
  o.cruise_speed_mps = request.cruise_speed_mps;
  return o;
}

int exportRoute(const ReplanningProblem& problem, const std::vector<int>& route,
                const RouteExportOptions& options, const std::string& path, const char* command,
                std::ostream& report) {
  const PredictedRouteExport exported = exportPredictedRoute(problem, route, options, path);
  const RoutePrediction& prediction = exported.prediction;
  if (!prediction.outcome.ok()) {
    std::vector<int> reached;
    for (std::size_t i = 0; i < route.size(); ++i)
      if (prediction.arrivals[i].t_s) reached.push_back(route[i]);
    std::cerr << "pdm " << command << ": warning: the simulator predicts route " << idListText(route)
              << " to fail (" << failureReasonName(prediction.outcome.failure)
              << " at t = " << fixedNumber(prediction.outcome.failure_time_s, 1) << " s"
              << (reached.empty() ? std::string(", before its first waypoint")
                                  : ", after reaching " + idListText(reached))
              << "); exporting it anyway\n";
  }
  if (!exported.written) {
    std::cerr << "pdm " << command << ": " << path << ": " << exported.error << "\n";
    return kExitBadInput;
  }
  const std::size_t items = route.size() - 1;
  report << "wrote " << path << " (" << routeFormatName(options.format) << ": route " << idListText(route)
         << ", " << items << (items == 1 ? " waypoint" : " waypoints") << " then "
         << (options.land ? "land at home" : "return to launch") << ")\n";
  return kExitOk;
}

}  // namespace pdm::cli
