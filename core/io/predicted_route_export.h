// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The export both `pdm export` and the station's File > Export route make: fly the chosen route with the
// simulator from the replanning start, put its predicted arrivals into the RouteExport, and save the file.
// A route predicted to fail is still written; the caller words the warning from `prediction`. Stateless;
// each call builds its own Simulator, so any thread may call.
#include <filesystem>
#include <string>
#include <vector>

#include "io/route_export.h"
#include "mission/replanning_problem.h"
#include "mission/route_prediction.h"

namespace pdm {

struct PredictedRouteExport {
  RoutePrediction prediction;  // of the route from problem.start, whether or not the file was written
  bool written = false;
  std::string error;  // why nothing was written (saveRouteFile's reason)
};

// `route`: ids after the fault, ending at home. Writes `path` in options.format.
[[nodiscard]] PredictedRouteExport exportPredictedRoute(const ReplanningProblem& problem,
                                                        const std::vector<int>& route,
                                                        const RouteExportOptions& options,
                                                        const std::filesystem::path& path);

}  // namespace pdm
