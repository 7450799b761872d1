// SPDX-License-Identifier: GPL-3.0-or-later
#include "vehicle_edits.h"

#include <charconv>
#include <cmath>

#include "io/number_text.h"
#include "io/vehicle_io.h"
#include "io/vehicle_param_table.h"

namespace pdm::station {
namespace {

constexpr const char* kCellPrefix = "battery_cell/";

std::string sourceOf(const VehicleParams& v, const std::string& key) {
  const auto it = v.parameter_sources.find(key);
  return it == v.parameter_sources.end() ? std::string() : it->second;
}

std::optional<double> parseNumber(const std::string& text) {
  std::size_t a = 0, b = text.size();
  while (a < b && std::isspace(static_cast<unsigned char>(text[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(text[b - 1]))) --b;
  double v = 0.0;
  const char* first = text.data() + a;
  if (a < b && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, text.data() + b, v);
  if (a == b || ec != std::errc() || ptr != text.data() + b || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::vector<VehicleRow> vehicleRows(const VehicleParams& v) {
  using K = VehicleRow::Kind;
  std::vector<VehicleRow> rows;
  rows.push_back({K::Name, "name", v.name, "", "", true, false});
  rows.push_back({K::Description, "description", v.description, "", "", true, false});
  for (const auto& spec : vehicleParamSpecs()) {
    const std::string key(spec.name);
    std::string value;
    if (spec.integer)
      value = integerText(v.*spec.integer);
    else if (!(spec.optional && !(v.*spec.real > 0.0)))
      value = shortestNumber(v.*spec.real);
    rows.push_back({K::Parameter, key, value, std::string(spec.unit), sourceOf(v, key), true, true});
  }
  const std::string cell_source = sourceOf(v, kBatteryCellSourceKey);
  if (v.fittedCell())
    rows.push_back({K::CellFile, "battery_cell", v.battery_cell_file, "file",
                    "a fitted cell (docs/battery.md)", false, false});
  for (const auto& spec : cellParamSpecs())
    rows.push_back({K::CellParameter, kCellPrefix + std::string(spec.name),
                    shortestNumber(v.cell.*spec.member), std::string(spec.unit),
                    v.fittedCell() ? "from " + v.battery_cell_file : cell_source, !v.fittedCell(),
                    !v.fittedCell()});
  return rows;
}

std::optional<std::string> setVehicleValue(VehicleParams& v, const std::string& key,
                                           const std::string& text) {
  if (key == "name") {
    if (text.empty()) return "a vehicle needs a name";
    v.name = text;
    return std::nullopt;
  }
  if (key == "description") {
    v.description = text;
    return std::nullopt;
  }
  const bool cell = key.rfind(kCellPrefix, 0) == 0;
  const std::string name = cell ? key.substr(std::string(kCellPrefix).size()) : key;
  if (cell) {
    if (v.fittedCell())
      return "the cell comes from " + v.battery_cell_file + ": fit or edit that file instead";
    for (const auto& spec : cellParamSpecs()) {
      if (spec.name != name) continue;
      const auto x = parseNumber(text);
      if (!x) return name + ": not a number";
      if (!spec.range.contains(*x)) return name + ": " + spec.range.describe();
      v.cell.*spec.member = *x;
      return std::nullopt;
    }
    return "unknown cell parameter " + name;
  }
  for (const auto& spec : vehicleParamSpecs()) {
    if (spec.name != name) continue;
    if (spec.optional && text.empty()) {
      v.*spec.real = 0.0;
      return std::nullopt;
    }
    const auto x = parseNumber(text);
    if (!x) return name + ": not a number";
    if (!spec.range.contains(*x)) return name + ": " + spec.range.describe();
    if (spec.integer) {
      if (*x != std::floor(*x)) return name + ": must be a whole number";
      v.*spec.integer = static_cast<int>(*x);
    } else {
      v.*spec.real = *x;
    }
    return std::nullopt;
  }
  return "unknown parameter " + name;
}

void setVehicleSource(VehicleParams& v, const std::string& key, const std::string& text) {
  const bool cell = key.rfind(kCellPrefix, 0) == 0;
  v.parameter_sources[cell ? std::string(kBatteryCellSourceKey) : key] = text;
}

}  // namespace pdm::station
