// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/battery_cell_file.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/json_pretty_writer.h"
#include "model/battery_param_names.h"

namespace pdm {

BatteryCellLoad parseBatteryCellText(std::string_view text, const std::string& file) {
  BatteryCellLoad r;
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // syntax errors and numbers out of range
    r.error = file + ": not valid JSON: " + e.what();
    return r;
  }
  if (!doc.is_object()) {
    r.error = file + ": expected a JSON object of battery parameters";
    return r;
  }
  BatteryCellFile cell;
  for (const auto& [key, value] : doc.items()) {
    const BatteryParamName* entry = findBatteryParam(key);
    if (!entry && key != kInitialSocName) {
      r.error = file + ": unknown battery parameter \"" + key + "\" (known: " + batteryParamNameList() +
                ", " + std::string(kInitialSocName) + ")";
      return r;
    }
    if (!value.is_number()) {
      r.error = file + ": " + key + " must be a number";
      return r;
    }
    const double v = value.get<double>();
    if (!entry) {
      if (!(v > 0.0 && v <= 1.0)) {
        r.error = file + ": " + key + " must be in (0, 1]";
        return r;
      }
      cell.initial_soc = v;
      continue;
    }
    if (auto error = checkBatteryParam(*entry, v); !error.empty()) {
      r.error = file + ": " + error;
      return r;
    }
    cell.params.*entry->member = v;
  }
  if (auto error = checkBatteryParams(cell.params); !error.empty()) {
    r.error = file + ": " + error;
    return r;
  }
  r.cell = cell;
  return r;
}

BatteryCellLoad loadBatteryCellFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {std::nullopt, path.string() + ": cannot open the file"};
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parseBatteryCellText(buffer.str(), path.string());
}

std::string writeBatteryCellText(const BatteryCellFile& cell) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& entry : batteryParamNames())
    j[std::string(entry.name)] = jsonNumber(cell.params.*entry.member);
  j[std::string(kInitialSocName)] = jsonNumber(cell.initial_soc);
  return j.dump(2) + "\n";  // one name per line: people read and edit these by hand
}

}  // namespace pdm
