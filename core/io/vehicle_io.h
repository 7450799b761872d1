// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reads and writes `pdm-vehicle` files (docs/formats.md#scenario-files-pdm-scenario-version-1; example scenarios/vehicles/edge540.json):
// every VehicleParams and BatteryParams field with its value, unit and source, and the profile drag table.
// `battery_cell` is the cell inline (an object of every cell parameter) or the path of a cell file
// (`pdm battery fit -o`, relative to the vehicle file). Every parameter but cells_parallel is required, units must match, unknown keys other than "x-..." are errors, and every
// problem is reported at once. "x-..." keys are accepted but not kept. Stateless functions, thread-safe.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/load_issue.h"
#include "model/vehicle_params.h"

namespace pdm {

struct VehicleLoadResult {
  std::optional<VehicleParams> vehicle;  // set exactly when issues is empty
  std::vector<LoadIssue> issues;
  [[nodiscard]] bool ok() const { return vehicle.has_value() && issues.empty(); }
};

// A whole pdm-vehicle document ("fileType" and "version" required). `base_dir`: where a `battery_cell` that
// names a cell file (docs/battery.md) is looked for.
VehicleLoadResult parseVehicleText(std::string_view text, const std::filesystem::path& base_dir = {});
// A vehicle object inside another document (a scenario's inline "vehicle"); "fileType" and "version" are
// optional there. Issue paths start with path_prefix (e.g. "/vehicle").
VehicleLoadResult parseVehicleJson(const nlohmann::json& j, const std::string& path_prefix,
                                   const std::filesystem::path& base_dir = {});
VehicleLoadResult loadVehicleFile(const std::filesystem::path& path);

// The vehicle as a pdm-vehicle document; parseVehicleText of it gives an equal VehicleParams.
std::string writeVehicleText(const VehicleParams& vehicle);
// The vehicle as a JSON object; with as_document false, without "fileType" and "version" (inline use).
nlohmann::ordered_json vehicleToJson(const VehicleParams& vehicle, bool as_document);

// The key of VehicleParams::parameter_sources that holds the source of the battery cell parameters.
inline constexpr const char* kBatteryCellSourceKey = "battery_cell";

}  // namespace pdm
