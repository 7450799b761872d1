// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The cell file of `pdm battery --params` and of `pdm battery fit -o` (docs/battery.md,
// docs/battery.md): a plain JSON object of battery parameter names (docs/simulator.md#battery-and-temperatures, SI units) laid
// over the default cell, plus `initial_soc`, the cell's state of charge when a measured discharge starts (a
// fitted cell that a charger leaves not quite at the model's SoC 1). A vehicle's `battery_cell` may name such
// a file. Plain value type and stateless functions, thread-safe.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "model/battery_params.h"

namespace pdm {

// The one name beside the BatteryParams members: SoC at the start of a discharge, in (0, 1].
inline constexpr std::string_view kInitialSocName = "initial_soc";

struct BatteryCellFile {
  BatteryParams params = BatteryParams::defaultCell();
  double initial_soc = 1.0;
  bool operator==(const BatteryCellFile&) const = default;
};

struct BatteryCellLoad {
  std::optional<BatteryCellFile> cell;  // set exactly when error is empty
  std::string error;                    // "FILE: ..." naming the key and the rule
};

[[nodiscard]] BatteryCellLoad parseBatteryCellText(std::string_view text, const std::string& file);
[[nodiscard]] BatteryCellLoad loadBatteryCellFile(const std::filesystem::path& path);

// Every battery parameter and initial_soc, numbers in shortest round-trip form; parses back equal.
[[nodiscard]] std::string writeBatteryCellText(const BatteryCellFile& cell);

}  // namespace pdm
