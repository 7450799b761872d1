// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The rules of docs/formats.md#scenario-files-pdm-scenario-version-1 applied to a parsed scenario document: resolves the vehicle, fills
// defaults, and reports every problem under its JSON pointer. Used by scenario_io; stateless, thread-safe.
#include <nlohmann/json.hpp>

#include <filesystem>

#include "io/scenario_io.h"

namespace pdm {

ScenarioLoadResult parseScenarioJson(const nlohmann::json& j, const std::filesystem::path& base_dir);

// Level-flight stall speed sqrt(2 m g / (rho S C_L,max)) with the ISA density at altitude_amsl_m.
double levelStallSpeed_mps(const VehicleParams& vehicle, double altitude_amsl_m);

}  // namespace pdm
