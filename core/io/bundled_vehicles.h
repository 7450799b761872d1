// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The vehicles compiled into pdm_core from scenarios/vehicles/*.json (cmake/EmbedVehicles.cmake), so that
// a scenario naming "edge540" loads wherever it is copied. Names are the file names without ".json".
// Stateless functions over immutable data, thread-safe.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/vehicle_io.h"
#include "model/vehicle_params.h"

namespace pdm {

// Generated: (name, file text) of each bundled vehicle, sorted by name.
const std::vector<std::pair<std::string_view, std::string_view>>& bundledVehicleTexts();

std::vector<std::string> bundledVehicleNames();
// The parsed vehicle; nothing for an unknown name (or a bundled file that does not load, which a test rules
// out).
std::optional<VehicleParams> bundledVehicle(const std::string& name);
// As bundledVehicle, with the load issues of the bundled text.
VehicleLoadResult loadBundledVehicle(const std::string& name);

}  // namespace pdm
