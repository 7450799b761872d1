// SPDX-License-Identifier: GPL-3.0-or-later
#include "import_command.h"

#include <charconv>
#include <iostream>

#include "io/bundled_vehicles.h"
#include "io/number_text.h"
#include "io/route_import.h"
#include "io/scenario_io.h"

namespace pdm::cli {
namespace {

struct ImportArgs {
  std::string input;
  std::string output;
  double reward = 10.0;
  std::string vehicle = "edge540";
  std::string name;
};

// "/waypoints/3/..." of the imported scenario -> where that waypoint came from in the input file.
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

int run(const ImportArgs& a) {
  const RouteImportResult imported = importRouteFile(a.input);
  for (const LoadIssue& note : imported.notes)
    std::cerr << "pdm import: " << a.input << ": note: " << note.toString() << "\n";
  if (!imported.ok()) {
    for (const LoadIssue& issue : imported.issues)
      std::cerr << "pdm import: " << a.input << ": " << issue.toString() << "\n";
    return kExitBadInput;
  }
  const VehicleLoadResult vehicle = loadBundledVehicle(a.vehicle);
  if (!vehicle.ok()) {
    std::string names;
    for (const std::string& n : bundledVehicleNames()) names += (names.empty() ? "" : ", ") + n;
    std::cerr << "pdm import: --vehicle: unknown vehicle '" << a.vehicle << "' (bundled vehicles: " << names
              << ")\n";
    return kExitBadInput;
  }

  ScenarioFromImportOptions options;
  options.name =
      a.name.empty() ? "Imported from " + std::filesystem::path(a.input).filename().string() : a.name;
  options.vehicle_ref = a.vehicle;
  options.vehicle = *vehicle.vehicle;
  options.reward = a.reward;
  const Scenario scenario = scenarioFromImport(imported, options);

  // The scenario must pass the loader's rules (airspeed above stall at each altitude, ranges) before it is
  // written; problems name the file's line or key.
  const auto out_dir = std::filesystem::absolute(a.output).parent_path();
  const ScenarioLoadResult check = parseScenarioText(writeScenarioText(scenario), out_dir);
  if (!check.ok()) {
    for (const LoadIssue& issue : check.issues)
      std::cerr << "pdm import: " << a.output << ": " << issue.toString() << origin(issue.path, imported)
                << "\n";
    return kExitBadInput;
  }
  std::string error;
  if (!saveScenarioFile(scenario, a.output, &error)) {
    std::cerr << "pdm import: -o: " << error << "\n";
    return kExitBadInput;
  }
  const GeoHome& h = scenario.home;
  std::cout << "wrote " << a.output << " (" << imported.waypoints.size() << " waypoints from " << a.input
            << ", home " << fixedNumber(h.lat_deg, 8) << ", " << fixedNumber(h.lon_deg, 8) << ", "
            << shortestNumber(h.alt_amsl_m) << " m AMSL)\n";
  return kExitOk;
}

}  // namespace

void addImportCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<ImportArgs>();
  auto* sub = app.add_subcommand("import",
                                 "Make a scenario from a ground-station mission file (QGroundControl .plan "
                                 "or QGC WPL 110 .waypoints): the "
                                 "file's home becomes waypoint 1 and the anchor of the local frame, its "
                                 "waypoints become 2..n+1 with the "
                                 "initial route 1..n+1,1 and no fault. Exit 0 when written, 2 on bad input.");
  sub->add_option("FILE", args->input, "mission file: FILE.plan or FILE.waypoints")->required();
  sub->add_option("-o,--output", args->output, "the scenario file to write")->required();
  sub->add_option("--reward", args->reward, "reward of every imported waypoint (home gets 0)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--vehicle", args->vehicle, "bundled vehicle of the scenario")->capture_default_str();
  sub->add_option("--name", args->name, "scenario name (default: \"Imported from FILE\")");
  sub->callback([&ctx, args] { runGuarded(ctx, "import", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
