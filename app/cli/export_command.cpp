// SPDX-License-Identifier: GPL-3.0-or-later
#include "export_command.h"

#include <iostream>

#include "mission/replanning_problem.h"
#include "number_checks.h"
#include "route_export_argument.h"
#include "scenario_argument.h"

namespace pdm::cli {
namespace {

struct ExportArgs {
  std::string scenario;
  std::string route;
  RouteExportRequest request;
};

int run(const ExportArgs& a) {
  const auto options = exportOptionsOrReport(a.request, "export");
  if (!options) return kExitBadInput;
  const auto scenario = loadScenarioOrReport(a.scenario, "export");
  if (!scenario) return kExitBadInput;
  std::string error;
  const auto route = parseRouteList(a.route, &error);
  if (!route) {
    std::cerr << "pdm export: --route: " << error << "\n";
    return kExitBadInput;
  }
  if (auto problem = routeProblem(*scenario, *route)) {
    std::cerr << "pdm export: --route: " << *problem << "\n";
    return kExitBadInput;
  }
  const auto problem = buildReplanningProblem(*scenario);
  return exportRoute(*problem, *route, *options, a.request.path, "export", std::cout);
}

}  // namespace

void addExportCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<ExportArgs>();
  auto* sub = app.add_subcommand(
      "export",
      "Write the route to fly after the fault (ending at home or a rally point) for a ground station: QGroundControl .plan, "
      "QGC WPL 110 .waypoints (Mission Planner), KML (Google Earth), GeoJSON, or CSV with the simulator's "
      "predictions at each waypoint. A route predicted to fail is still written, with a warning. Exit 0 when "
      "written, 2 on bad input.");
  sub->add_option("SCENARIO", args->scenario, "scenario file (pdm-scenario JSON)")->required();
  sub->add_option("--route", args->route, "waypoints to fly after the fault, ending at home or a rally point, e.g. 4,5,8,1")
      ->required();
  sub->add_option("--format", args->request.format,
                  "plan | waypoints | kml | geojson | csv (default: from the extension of -o)");
  sub->add_option("-o,--output", args->request.path, "the file to write")->required();
  sub->add_flag("--land", args->request.land, "end with a land item at home instead of return-to-launch");
  sub->add_option("--firmware", args->request.firmware, "firmwareType of a .plan: ardupilot (3) or px4 (12)")
      ->capture_default_str();
  sub->add_option("--cruise-speed", args->request.cruise_speed_mps,
                  "cruiseSpeed of a .plan in m/s (default: the vehicle's cruise speed)")
      ->check(positiveNumber());
  sub->callback([&ctx, args] { runGuarded(ctx, "export", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
