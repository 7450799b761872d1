// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared argument handling of the pdm subcommands: loading a scenario file with every problem reported on
// stderr, and parsing a route list such as "4,5,8,1".
#include <optional>
#include <string>
#include <vector>

#include "mission/scenario.h"

namespace pdm::cli {

// Loads and validates; on failure prints "pdm COMMAND: PATH: problem" lines to stderr and returns nullopt.
std::optional<Scenario> loadScenarioOrReport(const std::string& path, const char* command);

// Parses "4,5,8,1" into ids; nullopt with *error set for an empty list, a non-integer or a non-positive id.
std::optional<std::vector<int>> parseRouteList(const std::string& text, std::string* error);

// A route to fly after the fault names waypoints of the scenario and ends at home or at one of its rally
// points (docs/formats.md, "Geofences and rally points").
std::optional<std::string> routeProblem(const Scenario& scenario, const std::vector<int>& route);

}  // namespace pdm::cli
