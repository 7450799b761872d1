// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The measured-battery folder of `pdm bench battery` (docs/battery.md), laid out like NASA's PCoE exports:
// one sub-folder per cell holding dis_<cycle>_cap_<Ah>.csv discharges, and beside it <cell>_discharge.csv,
// the cell's capacity history. Pure functions over the file system.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "identification/capacity_history.h"

namespace pdm::cli {

struct CellRecords {
  std::string name;                        // the sub-folder, e.g. B0005
  std::map<int, std::string> discharges;   // cycle -> file
  std::optional<CapacityHistory> history;  // when <name>_discharge.csv reads
  std::string history_error;               // why it did not, when it exists
};

// Every sub-folder with at least one dis_<cycle>_*.csv, sorted by name; empty with `error` set when the
// folder does not exist or holds none.
[[nodiscard]] std::vector<CellRecords> findCellRecords(const std::string& dir, std::string* error);

// The bench's default --data: $PDM_BATTERY_DATA, else empty (the measured records are not in a clone:
// the bench then asks for --data).
[[nodiscard]] std::string defaultBatteryDataDir();

}  // namespace pdm::cli
