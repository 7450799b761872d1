// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario_validation.h"

#include "io/scenario_io.h"

namespace pdm::station {

std::vector<LoadIssue> validateScenario(const Scenario& scenario) {
  // Inline vehicle: the check does not depend on where a referenced vehicle file lives.
  Scenario inline_copy = scenario;
  inline_copy.vehicle_ref.clear();
  // A fitted cell named relative to its vehicle file: where it was found, since the copy has no file.
  if (!inline_copy.vehicle.battery_cell_path.empty())
    inline_copy.vehicle.battery_cell_file = inline_copy.vehicle.battery_cell_path;
  return parseScenarioText(writeScenarioText(inline_copy), {}).issues;
}

}  // namespace pdm::station
