// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_battery_data.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>

#include "io/capacity_history_reader.h"

namespace pdm::cli {
namespace {

// "dis_12_cap_1.8.csv" -> 12; nullopt for other names.
std::optional<int> cycleOf(const std::string& name) {
  if (name.rfind("dis_", 0) != 0 || name.size() < 9 || name.substr(name.size() - 4) != ".csv")
    return std::nullopt;
  int cycle = 0;
  const char* first = name.data() + 4;
  const auto [ptr, ec] = std::from_chars(first, name.data() + name.size(), cycle);
  if (ec != std::errc() || ptr == first || (*ptr != '_' && *ptr != '.')) return std::nullopt;
  return cycle;
}

}  // namespace

std::string defaultBatteryDataDir() {
  if (const char* env = std::getenv("PDM_BATTERY_DATA"); env && *env) return env;
  return std::string();  // no default folder: the measured records are not part of a clone
}

std::vector<CellRecords> findCellRecords(const std::string& dir, std::string* error) {
  namespace fs = std::filesystem;
  std::vector<CellRecords> cells;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    if (error) *error = dir + ": not a folder";
    return cells;
  }
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_directory()) continue;
    CellRecords c;
    c.name = entry.path().filename().string();
    for (const auto& f : fs::directory_iterator(entry.path(), ec))
      if (auto cycle = cycleOf(f.path().filename().string())) c.discharges[*cycle] = f.path().string();
    if (c.discharges.empty()) continue;
    const fs::path history = fs::path(dir) / (c.name + "_discharge.csv");
    if (fs::exists(history, ec)) {
      CapacityHistoryRead r = readCapacityHistoryCsv(history);
      if (r.history)
        c.history = std::move(r.history);
      else
        c.history_error = r.error;
    }
    cells.push_back(std::move(c));
  }
  std::sort(cells.begin(), cells.end(),
            [](const CellRecords& a, const CellRecords& b) { return a.name < b.name; });
  if (cells.empty() && error)
    *error = dir + ": no cell folder with dis_<cycle>_cap_<Ah>.csv discharges (the NASA PCoE layout)";
  return cells;
}

}  // namespace pdm::cli
