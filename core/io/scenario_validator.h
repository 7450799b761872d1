// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// validate(): every semantic rule of a `pdm-scenario` (docs/formats.md#scenario-files-pdm-scenario-version-1)
// applied to a Scenario in memory, e.g. one the station has just edited: ranges, unique ids, references
// (route, fault legs, rally points), route ends, fences, the kinematic vehicle, the vehicle's parameters.
// It reports what loading the scenario written to a file would report, with the same JSON pointers,
// messages and order; the vehicle counts as given inline (Scenario::vehicle, whatever vehicle_ref names),
// and a fitted battery cell as already checked when its file was read. The rules themselves live in
// io/scenario_rules.h, which the loader applies too. Pure function, thread-safe.
#include <vector>

#include "io/load_issue.h"
#include "mission/scenario.h"

namespace pdm {

[[nodiscard]] std::vector<LoadIssue> validate(const Scenario& scenario);

}  // namespace pdm
