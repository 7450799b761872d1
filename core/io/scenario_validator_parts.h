// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The pieces of validate() (io/scenario_validator.h), one per part of the file, each reporting under the
// JSON pointers the loader uses. Internal to io/; stateless, thread-safe.
#include <set>
#include <string>

#include "io/load_issue.h"
#include "io/value_range.h"
#include "mission/scenario.h"

namespace pdm::validation {

// A value as the loader sees it after the scenario is written: a NaN or an infinity is written as null
// (nlohmann-json), hence the loader's "must be a number (found null)".
bool checkNumber(double v, const std::string& path, ValueRange range, IssueList& issues);
bool checkInteger(long long v, const std::string& path, ValueRange range, IssueList& issues);

// The inline vehicle's name, parameters, cell and profile drag; returns whether it has no issue (the
// loader then uses it for the airspeed and fault checks).
bool validateVehicle(const VehicleParams& v, IssueList& issues);

// The blocks after "planning", in the loader's order: battery_health .. rally_points. `waypoint_ids`: the
// valid waypoint ids (rally ids must differ from them).
void validateBlocks(const Scenario& s, const std::set<int>& waypoint_ids, IssueList& issues);

}  // namespace pdm::validation
