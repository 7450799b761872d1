// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Checks an edited scenario against every rule of the loader
// (docs/formats.md#scenario-files-pdm-scenario-version-1) with the core's validate()
// (io/scenario_validator.h), which applies the rules the loader applies, so the editor and the file format
// can never disagree. Qt-free, stateless.
#include <vector>

#include "io/load_issue.h"
#include "mission/scenario.h"

namespace pdm::station {

[[nodiscard]] std::vector<LoadIssue> validateScenario(const Scenario& scenario);

}  // namespace pdm::station
