// SPDX-License-Identifier: GPL-3.0-or-later
// `pdm validate SCENARIO`: loads a scenario with every rule of docs/formats.md#scenario-files-pdm-scenario-version-1 and reports the result.
#include "validate_command.h"

#include <iostream>
#include <memory>
#include <string>

#include "io/scenario_io.h"
#include "io/waypoint_limits.h"
#include "mission/fence_warnings.h"

namespace pdm::cli {

void addValidateCommand(CLI::App& app, CommandContext& ctx) {
  auto* sub = app.add_subcommand(
      "validate",
      "Check a scenario file: keys, types, units, ranges, waypoint ids, route, faults and vehicle "
      "(docs/formats.md#scenario-files-pdm-scenario-version-1)");
  auto scenario = std::make_shared<std::string>();
  sub->add_option("SCENARIO", *scenario, "scenario file (JSON, \"fileType\": \"pdm-scenario\")")->required();
  sub->footer(
      "On success prints \"SCENARIO: valid (N waypoints, vehicle NAME)\" and exits 0.\n"
      "Otherwise prints every problem at once to stderr, one per line as \"PATH: MESSAGE\", where PATH is\n"
      "the JSON pointer of the offending value (e.g. \"/waypoints/3/airspeed_mps: must be > stall speed\n"
      "18.2\"), or the file name for problems of the whole file (unreadable, not JSON), and exits 2.\n"
      "A valid file may still get warnings on stderr, \"PATH: warning: MESSAGE\", for values the vehicle\n"
      "cannot fly as planned (a turn that stalls in thin air, a height the pack cannot climb to; see\n"
      "docs/formats.md, \"Plausibility warnings\"); they do not change the exit code.\n"
      "So do a waypoint or rally point outside an inclusion zone or inside an exclusion zone, and the\n"
      "initial route crossing a zone before the fault (docs/formats.md, \"Geofences and rally points\").");
  sub->callback([&ctx, scenario] {
    runGuarded(ctx, "validate", [&] {
      const auto result = loadScenarioFile(*scenario);
      if (!result.ok()) {
        for (const auto& issue : result.issues)
          std::cerr << (issue.path.empty() ? *scenario : issue.path) << ": " << issue.message << "\n";
        return kExitBadInput;
      }
      const Scenario& s = *result.scenario;
      for (std::size_t i = 0; i < s.waypoints.size(); ++i)
        for (const WaypointWarning& w : waypointWarnings(s.vehicle, s.home.alt_amsl_m, s.waypoints[i]))
          std::cerr << "/waypoints/" << i << "/" << w.key << ": warning: " << w.message << "\n";
      // Geofence warnings (docs/formats.md, "Geofences and rally points"): the file is valid all the same.
      for (const auto& w : fenceWarnings(s)) std::cerr << w.path << ": warning: " << w.message << "\n";
      std::cout << *scenario << ": valid (" << result.scenario->waypoints.size() << " waypoints, vehicle "
                << result.scenario->vehicle.name << ")\n";
      return kExitOk;
    });
  });
}

}  // namespace pdm::cli
