// SPDX-License-Identifier: GPL-3.0-or-later
#include "import_command.h"

#include <iostream>

#include "io/mission_import.h"
#include "io/number_text.h"
#include "io/op_instance.h"
#include "io/scenario_io.h"
#include "number_checks.h"

namespace pdm::cli {
namespace {

struct ImportArgs {
  std::string input;
  std::string output;
  double reward = 10.0;
  std::string vehicle = "edge540";
  std::string name;
  bool strict = false;
};

// An orienteering instance of the literature
// (docs/formats.md#the-kinematic-vehicle-and-the-orienteering-literatures-files): a kinematic scenario, node
// n as waypoint n.
int runOpInstance(const ImportArgs& a) {
  const OpReadResult read = readOpInstanceFile(a.input);
  if (!read.ok()) {
    for (const LoadIssue& issue : read.issues)
      std::cerr << "pdm import: " << a.input << ": " << issue.toString() << "\n";
    return kExitBadInput;
  }
  Scenario scenario = opInstanceScenario(*read.instance);
  if (!a.name.empty()) scenario.name = a.name;
  // What is written must load: every rule of the scenario loader, checked on the text itself.
  const ScenarioLoadResult check = parseScenarioText(writeScenarioText(scenario), ".");
  if (!check.ok()) {
    for (const LoadIssue& issue : check.issues)
      std::cerr << "pdm import: " << a.input << ": the scenario would break a rule: " << issue.toString()
                << "\n";
    return kExitBadInput;
  }
  try {
    saveScenarioFile(scenario, a.output);
  } catch (const FileError& e) {
    std::cerr << "pdm import: -o: " << e.what() << "\n";
    return kExitBadInput;
  }
  const KinematicSettings& k = *scenario.kinematic;
  std::cout << "wrote " << a.output << " (" << scenario.waypoints.size() << " waypoints from " << a.input
            << ", kinematic, budget " << shortestNumber(k.budget) << ", ends at " << k.end_id << ")\n";
  return kExitOk;
}

int run(const ImportArgs& a) {
  if (isOpInstanceFile(a.input)) return runOpInstance(a);
  MissionImportOptions options;
  options.name = a.name;
  options.vehicle = a.vehicle;
  options.reward = a.reward;
  options.strict = a.strict;
  options.scenario_dir = std::filesystem::absolute(a.output).parent_path();
  const MissionImportResult imported = importMissionFile(a.input, options);
  for (const LoadIssue& note : imported.file.notes)
    std::cerr << "pdm import: " << a.input << ": note: " << note.toString() << "\n";
  if (!imported.file.ok()) {
    for (const LoadIssue& issue : imported.file.issues)
      std::cerr << "pdm import: " << a.input << ": " << issue.toString() << "\n";
    return kExitBadInput;
  }
  if (!imported.vehicle_problem.empty()) {
    std::cerr << "pdm import: --vehicle: " << imported.vehicle_problem << "\n";
    return kExitBadInput;
  }
  // The scenario breaks a rule of the loader; each problem names the input's line or key.
  if (!imported.ok()) {
    for (const std::string& problem : imported.scenario_problems)
      std::cerr << "pdm import: " << a.output << ": " << problem << "\n";
    return kExitBadInput;
  }
  const Scenario& scenario = *imported.scenario;
  try {
    saveScenarioFile(scenario, a.output);
  } catch (const FileError& e) {
    std::cerr << "pdm import: -o: " << e.what() << "\n";
    return kExitBadInput;
  }
  const GeoHome& h = scenario.home;
  std::cout << "wrote " << a.output << " (" << imported.file.waypoints.size() << " waypoints from " << a.input
            << ", home " << fixedNumber(h.lat_deg, 8) << ", " << fixedNumber(h.lon_deg, 8) << ", "
            << shortestNumber(h.alt_amsl_m) << " m AMSL)\n";
  return kExitOk;
}

}  // namespace

void addImportCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<ImportArgs>();
  auto* sub =
      app.add_subcommand("import",
                         "Make a scenario from a ground-station mission file (QGroundControl .plan "
                         "or QGC WPL 110 .waypoints): the "
                         "file's home becomes waypoint 1 and the anchor of the local frame, its "
                         "waypoints become 2..n+1 with the "
                         "initial route 1..n+1,1 and no fault; a .plan's geofence and rally points come "
                         "along. Or from an orienteering instance of "
                         "the literature (FILE.txt in the Tsiligirides / Chao layout, FILE.oplib "
                         "from OPLib): a kinematic scenario whose waypoint n is the file's node n "
                         "(docs/formats.md). Exit 0 when written, 2 on bad input.");
  sub->add_option("FILE", args->input,
                  "mission file: FILE.plan or FILE.waypoints; orienteering instance: FILE.txt or FILE.oplib")
      ->required();
  sub->add_option("-o,--output", args->output, "the scenario file to write")->required();
  sub->add_option(
         "--reward", args->reward,
         "reward of every imported waypoint (home gets 0); an orienteering instance keeps its scores")
      ->capture_default_str()
      ->check(nonNegativeNumber());
  sub->add_option("--vehicle", args->vehicle, "bundled vehicle of the scenario")->capture_default_str();
  sub->add_option("--name", args->name, "scenario name (default: \"Imported from FILE\")");
  sub->add_flag("--strict", args->strict,
                "refuse items whose altitude is above terrain (frame 10, or QGroundControl's AltitudeMode 3 "
                "without a terrain height) instead of taking it above home with a note");
  sub->callback([&ctx, args] { runGuarded(ctx, "import", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
