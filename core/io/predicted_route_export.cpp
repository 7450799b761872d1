// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/predicted_route_export.h"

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
  e.options = options;
  result.written = saveRouteFile(e, path, &result.error);
  return result;
}

}  // namespace pdm
