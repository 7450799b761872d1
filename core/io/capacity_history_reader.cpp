// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/capacity_history_reader.h"

#include <array>
#include <cmath>

#include "io/csv_table.h"

namespace pdm {
namespace {

constexpr std::array<std::string_view, 2> kCycleNames{"cycle", "discharge"};
constexpr std::array<std::string_view, 2> kCapacityNames{"capacity_ah", "capacity"};

CapacityHistoryRead fromTable(const CsvTable& t) {
  CapacityHistoryRead r;
  const auto ci = t.findColumn(kCycleNames);
  const auto ki = t.findColumn(kCapacityNames);
  if (!ci || !ki) {
    r.error = t.file + ": no " + std::string(ci ? "capacity" : "cycle") + " column (expected " +
              (ci ? "capacity_ah or capacity" : "cycle or discharge") + ")";
    return r;
  }
  if (t.rows.size() < 2) {
    r.error = t.file + ": too few rows (" + std::to_string(t.rows.size()) + "; a history needs at least 2)";
    return r;
  }
  const CsvNumbers cycles = numberColumn(t, *ci), caps = numberColumn(t, *ki);
  for (const CsvNumbers* c : {&cycles, &caps})
    if (!c->error.empty()) {
      r.error = c->error;
      return r;
    }
  CapacityHistory h;
  h.file = t.file;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double c = cycles.values[i];
    if (c != std::floor(c) || c < 0.0 || c > 1e9) {
      r.error = t.where(i, *ci) + ": a cycle must be a whole number >= 0";
      return r;
    }
    if (i > 0 && !(c > cycles.values[i - 1])) {
      r.error = t.where(i, *ci) + ": cycles must increase";
      return r;
    }
    if (!(caps.values[i] > 0.0)) {
      r.error = t.where(i, *ki) + ": a capacity must be > 0 Ah";
      return r;
    }
    h.cycle.push_back(static_cast<int>(c));
    h.capacity_ah.push_back(caps.values[i]);
  }
  r.history = std::move(h);
  return r;
}

}  // namespace

CapacityHistoryRead parseCapacityHistoryCsv(std::string_view text, const std::string& file) {
  CsvReadResult csv = parseCsvText(text, file);
  if (!csv.table) return {std::nullopt, csv.error};
  return fromTable(*csv.table);
}

CapacityHistoryRead readCapacityHistoryCsv(const std::filesystem::path& path) {
  CsvReadResult csv = readCsvFile(path);
  if (!csv.table) return {std::nullopt, csv.error};
  return fromTable(*csv.table);
}

}  // namespace pdm
