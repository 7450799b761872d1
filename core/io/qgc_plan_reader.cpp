// SPDX-License-Identifier: GPL-3.0-or-later
// QGroundControl .plan import, with the checks of QGroundControl's own loaders (JsonHelper::validateKeys):
// fileType "Plan", mission version 2, plannedHomePosition [lat, lon, alt AMSL], items whose SimpleItems
// hold command, frame, exactly 7 params (number or null) and a boolean autoContinue. ComplexItems (survey,
// corridor, landing patterns) are skipped with a note. Other keys are left alone: QGroundControl adds more
// with each release.
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "io/file_header.h"
#include "io/json_document.h"
#include "io/json_object_reader.h"
#include "io/mission_item_import.h"
#include "io/route_import.h"

namespace pdm {
namespace {

constexpr long long kPlanVersion = 1;
constexpr long long kMissionVersion = 2;

void readItem(const nlohmann::json& j, const std::string& path, int sequence, MissionItemImporter& importer,
              IssueList& issues) {
  JsonObjectReader item(j, path, issues);
  if (!item.isObject()) return;
  const auto type = item.string("type", Presence::Required);
  if (!type) return;
  if (*type == "ComplexItem") {
    const nlohmann::json* kind = item.find("complexItemType", Presence::Optional);
    const std::string name = kind && kind->is_string() ? kind->get<std::string>() : std::string("unknown");
    importer.note(path, "complex item (" + name + ") not imported: only simple items become waypoints");
    return;
  }
  if (*type != "SimpleItem") {
    issues.add(item.pathOf("type"), "must be \"SimpleItem\" or \"ComplexItem\" (found \"" + *type + "\")");
    return;
  }
  const std::size_t before = issues.size();
  const auto command = item.integer("command", Presence::Required, ValueRange::closed(0, 65535));
  const auto frame = item.integer("frame", Presence::Required, ValueRange::closed(0, 255));
  if (const nlohmann::json* ac = item.find("autoContinue", Presence::Required); ac && !ac->is_boolean())
    issues.add(item.pathOf("autoContinue"),
               std::string("must be a JSON boolean (found ") + ac->type_name() + ")");
  std::optional<long long> jump;
  if (item.has("doJumpId")) jump = item.integer("doJumpId", Presence::Optional);
  const nlohmann::json* params = item.array("params", Presence::Required);
  double values[7] = {};
  if (params) {
    const std::string params_path = item.pathOf("params");
    if (params->size() != 7) {
      issues.add(params_path, "must hold exactly 7 values (found " + std::to_string(params->size()) + ")");
    } else {
      for (std::size_t i = 0; i < 7; ++i) {
        const nlohmann::json& v = (*params)[i];
        if (v.is_null()) {
          values[i] = std::numeric_limits<double>::quiet_NaN();  // QGroundControl writes NaN as null
        } else if (v.is_number()) {
          values[i] = v.get<double>();
        } else {
          issues.add(jsonPointerChild(params_path, i),
                     std::string("must be a number or null (found ") + v.type_name() + ")");
        }
      }
    }
  }
  if (issues.size() != before || !command || !frame || !params) return;
  MissionItemFields f;
  f.sequence = jump ? static_cast<int>(*jump) : sequence;
  f.command = static_cast<int>(*command);
  f.frame = static_cast<int>(*frame);
  f.lat_deg = values[4];
  f.lon_deg = values[5];
  f.alt_m = values[6];
  const std::string params_path = item.pathOf("params");
  importer.add(
      f, {path, jsonPointerChild(params_path, std::size_t{4}), jsonPointerChild(params_path, std::size_t{5}),
          jsonPointerChild(params_path, std::size_t{6})});
}

}  // namespace

RouteImportResult parsePlanText(std::string_view text) {
  IssueList issues;
  MissionItemImporter importer(issues);
  const auto doc = parseJsonDocument(text, issues);
  auto finish = [&] { return importer.finish(); };
  if (!doc) return finish();
  JsonObjectReader root(*doc, "", issues);
  if (!root.isObject() || !readFileHeader(root, "Plan", kPlanVersion, Presence::Required)) return finish();
  root.string("groundStation", Presence::Optional);
  auto mission = root.object("mission", Presence::Required);
  if (!mission) return finish();
  if (auto v = mission->integer("version", Presence::Required); v && *v != kMissionVersion)
    issues.add(mission->pathOf("version"),
               "must be " + std::to_string(kMissionVersion) + " (found " + std::to_string(*v) + ")");
  mission->integer("firmwareType", Presence::Optional);

  const std::string home_path = mission->pathOf("plannedHomePosition");
  if (const nlohmann::json* home = mission->array("plannedHomePosition", Presence::Required)) {
    if (home->size() != 3) {
      issues.add(home_path,
                 "must be [lat, lon, alt AMSL] (found " + std::to_string(home->size()) + " values)");
    } else {
      const auto lat = readNumber((*home)[0], jsonPointerChild(home_path, std::size_t{0}), issues);
      const auto lon = readNumber((*home)[1], jsonPointerChild(home_path, std::size_t{1}), issues);
      const auto alt = readNumber((*home)[2], jsonPointerChild(home_path, std::size_t{2}), issues);
      if (lat && lon && alt) importer.setHome(*lat, *lon, *alt, home_path);
    }
  }
  const nlohmann::json* items = mission->array("items", Presence::Required);
  if (items) {
    const std::string items_path = mission->pathOf("items");
    for (std::size_t i = 0; i < items->size(); ++i)
      readItem((*items)[i], jsonPointerChild(items_path, i), static_cast<int>(i) + 1, importer, issues);
  }
  return finish();
}

}  // namespace pdm
