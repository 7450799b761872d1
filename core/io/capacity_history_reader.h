// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reads a capacity history CSV (docs/battery.md): a header, the cycle in `cycle` | `discharge`, the
// capacity in `capacity_ah` | `capacity` (Ah), found ignoring case; other columns are ignored (the NASA
// `B0005_discharge.csv` reads as it is). Cycles must be increasing integers, capacities finite and > 0;
// errors name the file, row and column. Stateless functions, thread-safe.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "identification/capacity_history.h"

namespace pdm {

struct CapacityHistoryRead {
  std::optional<CapacityHistory> history;  // set exactly when error is empty
  std::string error;
};

[[nodiscard]] CapacityHistoryRead parseCapacityHistoryCsv(std::string_view text, const std::string& file);
[[nodiscard]] CapacityHistoryRead readCapacityHistoryCsv(const std::filesystem::path& path);

}  // namespace pdm
