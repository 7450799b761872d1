// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reads, validates and writes `pdm-scenario` files (docs/formats.md#scenario-files-pdm-scenario-version-1). Loading reports every problem at
// once, each with its JSON pointer and rule, and never crashes or hangs on hostile input. Writing gives
// stable text (2-space indent, keys in docs/formats.md order) that loads back to an equal Scenario.
// Stateless functions, safe to call from any thread.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/load_issue.h"
#include "mission/scenario.h"
#include "pdm/error.h"

namespace pdm {

inline constexpr long long kScenarioFormatVersion = 1;

struct ScenarioLoadResult {
  std::optional<Scenario> scenario;  // set exactly when issues is empty
  std::vector<LoadIssue> issues;
  [[nodiscard]] bool ok() const { return scenario.has_value() && issues.empty(); }
};

// base_dir: the directory a vehicle path in the file is relative to (the scenario file's directory).
ScenarioLoadResult parseScenarioText(std::string_view text, const std::filesystem::path& base_dir);
ScenarioLoadResult loadScenarioFile(const std::filesystem::path& path);

// The vehicle is written as Scenario::vehicle_ref when that is set (a bundled name, or a path relative to
// the directory the file will be loaded from), else inline from Scenario::vehicle. Top-level "x-..."
// extensions are written back after the standard keys (loading stores each as compact JSON, keys sorted;
// "x-..." keys inside other objects are accepted but not kept).
std::string writeScenarioText(const Scenario& scenario);
// Writes a temporary file in the target's directory and renames it over the target, so that a crash never
// leaves a half-written scenario. Throws pdm::FileError (where(): the path) with the reason.
void saveScenarioFile(const Scenario& scenario, const std::filesystem::path& path);

}  // namespace pdm
