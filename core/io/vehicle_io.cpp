// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/vehicle_io.h"

#include <stdexcept>

#include "io/battery_cell_file.h"
#include "io/file_header.h"
#include "io/json_document.h"
#include "io/json_object_reader.h"
#include "io/json_pretty_writer.h"
#include "io/vehicle_param_table.h"

namespace pdm {
namespace {

constexpr std::string_view kFileType = "pdm-vehicle";
constexpr long long kVersion = 1;

void readUnit(JsonObjectReader& entry, std::string_view expected) {
  if (auto unit = entry.string("unit", Presence::Required); unit && *unit != expected)
    entry.issues().add(entry.pathOf("unit"),
                       "must be \"" + std::string(expected) + "\" (found \"" + *unit + "\")");
}

void readParameters(JsonObjectReader& root, VehicleParams& v) {
  auto params = root.object("parameters", Presence::Required);
  if (!params) return;
  for (const auto& spec : vehicleParamSpecs()) {
    auto entry = params->object(spec.name, spec.optional ? Presence::Optional : Presence::Required);
    if (!entry) continue;
    readUnit(*entry, spec.unit);
    if (auto source = entry->string("source", Presence::Required); source && !source->empty())
      v.parameter_sources[std::string(spec.name)] = *source;
    if (spec.real) {
      if (auto x = entry->number("value", Presence::Required, spec.range)) v.*spec.real = *x;
    } else if (auto n = entry->integer("value", Presence::Required, spec.range)) {
      v.*spec.integer = static_cast<int>(*n);
    }
    entry->finish();
  }
  params->finish();
}

// `battery_cell` as a path: the cell file laid over the default cell, its initial_soc kept.
void readBatteryCellFile(JsonObjectReader& root, const std::filesystem::path& base_dir, VehicleParams& v) {
  const std::string ref = root.find("battery_cell", Presence::Required)->get<std::string>();
  if (ref.empty()) {
    root.issues().add(root.pathOf("battery_cell"), "must name a cell file or be an object of cell parameters");
    return;
  }
  const std::filesystem::path where = std::filesystem::absolute(base_dir / ref);
  BatteryCellLoad r = loadBatteryCellFile(where);
  if (!r.cell) {
    root.issues().add(root.pathOf("battery_cell"), r.error);
    return;
  }
  v.cell = r.cell->params;
  v.cell_initial_soc = r.cell->initial_soc;
  v.battery_cell_file = ref;
  v.battery_cell_path = where.lexically_normal().string();
}

void readBatteryCell(JsonObjectReader& root, const std::filesystem::path& base_dir, VehicleParams& v) {
  if (const auto* ref = root.find("battery_cell", Presence::Optional); ref && ref->is_string()) {
    readBatteryCellFile(root, base_dir, v);
    return;
  }
  auto cell = root.object("battery_cell", Presence::Required);
  if (!cell) return;
  if (auto source = cell->string("source", Presence::Required); source && !source->empty())
    v.parameter_sources[kBatteryCellSourceKey] = *source;
  for (const auto& spec : cellParamSpecs()) {
    auto entry = cell->object(spec.name, Presence::Required);
    if (!entry) continue;
    readUnit(*entry, spec.unit);
    if (auto x = entry->number("value", Presence::Required, spec.range)) v.cell.*spec.member = *x;
    entry->finish();
  }
  cell->finish();
}

std::optional<std::vector<double>> readNumbers(const nlohmann::json* array, const std::string& path,
                                               IssueList& issues, ValueRange range) {
  if (!array) return std::nullopt;
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < array->size(); ++i) {
    if (auto x = readNumber((*array)[i], jsonPointerChild(path, i), issues, range))
      out.push_back(*x);
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

void readProfileDrag(JsonObjectReader& root, VehicleParams& v) {
  auto pd = root.object("profile_drag", Presence::Required);
  if (!pd) return;
  auto& issues = pd->issues();
  const auto source = pd->string("source", Presence::Required);
  const auto alpha = readNumbers(pd->array("alpha_deg", Presence::Required), pd->pathOf("alpha_deg"), issues,
                                 ValueRange::closed(0.0, 90.0));
  const auto reynolds = readNumbers(pd->array("reynolds", Presence::Required), pd->pathOf("reynolds"), issues,
                                    ValueRange::positive());
  std::optional<std::vector<std::vector<double>>> cd;
  if (const auto* rows = pd->array("cd", Presence::Required)) {
    cd.emplace();
    for (std::size_t i = 0; i < rows->size(); ++i) {
      const std::string row_path = jsonPointerChild(pd->pathOf("cd"), i);
      const auto row = expectArray((*rows)[i], row_path, issues)
                           ? readNumbers(&(*rows)[i], row_path, issues, ValueRange::nonNegative())
                           : std::nullopt;
      if (row)
        cd->push_back(*row);
      else
        cd.reset();
      if (!cd) break;
    }
  }
  pd->finish();
  if (!source || !alpha || !reynolds || !cd) return;
  try {
    v.profile_drag = ProfileDragTable(*alpha, *reynolds, *cd, *source);
  } catch (const std::invalid_argument& e) {
    std::string what = e.what();
    if (what.rfind("ProfileDragTable: ", 0) == 0) what = what.substr(18);
    issues.add(pd->path(), what);
  }
}

VehicleLoadResult parseVehicleObject(const nlohmann::json& j, const std::string& prefix, Presence header,
                                     const std::filesystem::path& base_dir) {
  IssueList issues;
  VehicleParams v;
  v.parameter_sources.clear();
  JsonObjectReader root(j, prefix, issues);
  if (root.isObject() && readFileHeader(root, kFileType, kVersion, header)) {
    if (auto name = root.string("name", Presence::Required)) {
      if (name->empty())
        issues.add(root.pathOf("name"), "must not be empty");
      else
        v.name = *name;
    }
    if (auto description = root.string("description", Presence::Optional)) v.description = *description;
    readParameters(root, v);
    readBatteryCell(root, base_dir, v);
    readProfileDrag(root, v);
    root.finish();
  }
  VehicleLoadResult r;
  r.issues = issues.take();
  if (r.issues.empty()) r.vehicle = std::move(v);
  return r;
}

std::string sourceOf(const VehicleParams& v, const std::string& key) {
  const auto it = v.parameter_sources.find(key);
  return it == v.parameter_sources.end() ? std::string() : it->second;
}

nlohmann::ordered_json numbers(const std::vector<double>& xs) {
  auto a = nlohmann::ordered_json::array();
  for (double x : xs) a.push_back(jsonNumber(x));
  return a;
}

}  // namespace

VehicleLoadResult parseVehicleJson(const nlohmann::json& j, const std::string& path_prefix,
                                   const std::filesystem::path& base_dir) {
  return parseVehicleObject(j, path_prefix, Presence::Optional, base_dir);
}

VehicleLoadResult parseVehicleText(std::string_view text, const std::filesystem::path& base_dir) {
  IssueList issues;
  const auto j = parseJsonDocument(text, issues);
  if (!j) return {std::nullopt, issues.take()};
  return parseVehicleObject(*j, "", Presence::Required, base_dir);
}

VehicleLoadResult loadVehicleFile(const std::filesystem::path& path) {
  IssueList issues;
  const auto text = readDocumentFile(path, issues);
  if (!text) return {std::nullopt, issues.take()};
  return parseVehicleText(*text, path.parent_path());
}

nlohmann::ordered_json vehicleToJson(const VehicleParams& v, bool as_document) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  if (as_document) {
    j["fileType"] = kFileType;
    j["version"] = kVersion;
  }
  j["name"] = v.name;
  j["description"] = v.description;
  auto params = nlohmann::ordered_json::object();
  for (const auto& spec : vehicleParamSpecs()) {
    const std::string name(spec.name);
    if (spec.optional && spec.real && !(v.*spec.real > 0.0)) continue;
    params[name] = {{"value", spec.real ? jsonNumber(v.*spec.real) : nlohmann::ordered_json(v.*spec.integer)},
                    {"unit", spec.unit},
                    {"source", sourceOf(v, name)}};
  }
  j["parameters"] = std::move(params);
  if (v.fittedCell()) {
    j["battery_cell"] = v.battery_cell_file;
  } else {
    auto cell = nlohmann::ordered_json::object();
    cell["source"] = sourceOf(v, kBatteryCellSourceKey);
    for (const auto& spec : cellParamSpecs())
      cell[std::string(spec.name)] = {{"value", jsonNumber(v.cell.*spec.member)}, {"unit", spec.unit}};
    j["battery_cell"] = std::move(cell);
  }
  auto rows = nlohmann::ordered_json::array();
  for (const auto& row : v.profile_drag.values()) rows.push_back(numbers(row));
  j["profile_drag"] = {{"source", v.profile_drag.source()},
                       {"alpha_deg", numbers(v.profile_drag.alphaDeg())},
                       {"reynolds", numbers(v.profile_drag.reynolds())},
                       {"cd", std::move(rows)}};
  return j;
}

std::string writeVehicleText(const VehicleParams& vehicle) {
  return prettyJson(vehicleToJson(vehicle, true));
}

}  // namespace pdm
