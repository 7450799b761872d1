// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/predicted_route_export.h"

#include <algorithm>

namespace pdm {

PredictedRouteExport exportPredictedRoute(const ReplanningProblem& problem, const std::vector<int>& route,
                                          const RouteExportOptions& options,
                                          const std::filesystem::path& path) {
  PredictedRouteExport result;
  result.prediction = predictRoute(problem, route);
  RouteExport e;
  e.scenario = problem.scenario;
  e.route = route;
  e.arrivals = result.prediction.arrivals;
  // The detour points of each leg flown, so that the aircraft flies around the zones as predicted.
  if (std::any_of(result.prediction.legs.begin(), result.prediction.legs.end(),
                  [](const FlownLeg& l) { return !l.detour.empty(); })) {
    e.detours.assign(route.size(), {});
    for (std::size_t i = 0; i < route.size() && i < result.prediction.legs.size(); ++i)
      for (const Waypoint& d : result.prediction.legs[i].detour)
        e.detours[i].push_back({d.x_m, d.y_m, d.z_m});
  }
  e.options = options;
  result.written = saveRouteFile(e, path, &result.error);
  return result;
}

}  // namespace pdm
