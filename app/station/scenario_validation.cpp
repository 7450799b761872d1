// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario_validation.h"

#include "io/scenario_io.h"

namespace pdm::station {

std::vector<LoadIssue> validateScenario(const Scenario& scenario) {
  // Inline vehicle: the check does not depend on where a referenced vehicle file lives.
  Scenario inline_copy = scenario;
  inline_copy.vehicle_ref.clear();
  return parseScenarioText(writeScenarioText(inline_copy), {}).issues;
}

}  // namespace pdm::station
