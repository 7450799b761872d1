// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/bundled_vehicles.h"

namespace pdm {

std::vector<std::string> bundledVehicleNames() {
  std::vector<std::string> names;
  for (const auto& [name, text] : bundledVehicleTexts()) names.emplace_back(name);
  return names;
}

VehicleLoadResult loadBundledVehicle(const std::string& name) {
  for (const auto& [n, text] : bundledVehicleTexts())
    if (n == name) return parseVehicleText(text);
  return {std::nullopt, {{"", "no bundled vehicle named \"" + name + "\""}}};
}

std::optional<VehicleParams> bundledVehicle(const std::string& name) {
  return loadBundledVehicle(name).vehicle;
}

}  // namespace pdm
