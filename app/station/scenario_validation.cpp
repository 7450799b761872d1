// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario_validation.h"

#include "io/scenario_validator.h"

namespace pdm::station {

std::vector<LoadIssue> validateScenario(const Scenario& scenario) {
  return validate(scenario);
}

}  // namespace pdm::station
