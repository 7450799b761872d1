// SPDX-License-Identifier: GPL-3.0-or-later
// QGroundControl .plan import, with the checks of QGroundControl's own loaders (JsonHelper::validateKeys):
// fileType "Plan", mission version 2, plannedHomePosition [lat, lon, alt AMSL], items whose SimpleItems
// hold command, frame, exactly 7 params (number or null) and a boolean autoContinue, with QGroundControl's
// `Altitude` / `AltitudeMode` / `AMSLAltAboveTerrain` read where present. ComplexItems (survey, corridor,
// landing patterns) are skipped with a note. `geoFence` version 2 (polygons [{inclusion, polygon: [[lat,
// lon],
// ...]}], circles [{inclusion, circle: {center: [lat, lon], radius}}]) and `rallyPoints` version 2 ([lat,
// lon, alt relative]) or 3 ({coordinate, frame}) become local zones and points. Other keys are left alone:
// QGroundControl adds more with each release.
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "io/file_header.h"
#include "io/geodesy.h"
#include "io/json_document.h"
#include "io/json_object_reader.h"
#include "io/mav_command.h"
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
  f.param1 = values[0];
  f.param2 = values[1];
  f.lat_deg = values[4];
  f.lon_deg = values[5];
  f.alt_m = values[6];
  auto optionalNumber = [&](const char* key) -> std::optional<double> {
    const nlohmann::json* v = item.find(key, Presence::Optional);
    return v && v->is_number() ? std::optional<double>(v->get<double>()) : std::nullopt;
  };
  f.altitude = optionalNumber("Altitude");
  if (auto mode = optionalNumber("AltitudeMode")) f.altitude_mode = static_cast<int>(*mode);
  f.amsl_alt_above_terrain = optionalNumber("AMSLAltAboveTerrain");
  const std::string params_path = item.pathOf("params");
  importer.add(
      f, {path, jsonPointerChild(params_path, std::size_t{4}), jsonPointerChild(params_path, std::size_t{5}),
          jsonPointerChild(params_path, std::size_t{6})});
}

// [lat, lon] (or [lat, lon, alt]) as a local point, the altitude taken as AMSL when `amsl`, else relative to
// home; nothing when malformed (reported).
std::optional<LocalPoint> readCoordinate(const nlohmann::json& v, const std::string& path,
                                         const LocalFrame& frame, IssueList& issues, bool with_altitude,
                                         bool amsl = false) {
  if (!v.is_array() || v.size() < (with_altitude ? 3u : 2u)) {
    issues.add(path, with_altitude ? "must be [lat, lon, alt]" : "must be [lat, lon]");
    return std::nullopt;
  }
  const auto lat =
      readNumber(v[0], jsonPointerChild(path, std::size_t{0}), issues, ValueRange::closed(-90, 90));
  const auto lon =
      readNumber(v[1], jsonPointerChild(path, std::size_t{1}), issues, ValueRange::closed(-180, 180));
  std::optional<double> alt = 0.0;
  if (with_altitude) alt = readNumber(v[2], jsonPointerChild(path, std::size_t{2}), issues);
  if (!lat || !lon || !alt) return std::nullopt;
  return frame.toLocal(*lat, *lon, amsl ? *alt : frame.home().alt_amsl_m + *alt);
}

std::optional<bool> readInclusion(JsonObjectReader& r) {
  const nlohmann::json* v = r.find("inclusion", Presence::Required);
  if (v && !v->is_boolean()) r.issues().add(r.pathOf("inclusion"), "must be a JSON boolean");
  return v && v->is_boolean() ? std::optional<bool>(v->get<bool>()) : std::nullopt;
}

void readGeoFence(JsonObjectReader& root, const LocalFrame& frame, RouteImportResult& out,
                  MissionItemImporter& importer) {
  auto fence = root.object("geoFence", Presence::Optional);
  if (!fence) return;
  IssueList& issues = fence->issues();
  const auto version = fence->integer("version", Presence::Optional);
  if (!version || *version == 1) {
    importer.note(fence->path(),
                  "geoFence of version 1 (or without a version) ignored, as QGroundControl does");
    return;
  }
  if (*version != 2)
    return issues.add(fence->pathOf("version"), "must be 2 (found " + std::to_string(*version) + ")");
  Geofence g;
  if (const nlohmann::json* list = fence->array("polygons", Presence::Required)) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      JsonObjectReader p((*list)[i], jsonPointerChild(fence->pathOf("polygons"), i), issues);
      if (!p.isObject()) continue;
      FencePolygon polygon;
      const auto inclusion = readInclusion(p);
      const nlohmann::json* vertices = p.array("polygon", Presence::Required);
      if (!inclusion || !vertices) continue;
      polygon.inclusion = *inclusion;
      for (std::size_t k = 0; k < vertices->size(); ++k)
        if (auto q = readCoordinate((*vertices)[k], jsonPointerChild(p.pathOf("polygon"), k), frame, issues,
                                    false))
          polygon.points.push_back({q->x_m, q->y_m});
      g.polygons.push_back(std::move(polygon));
    }
  }
  if (const nlohmann::json* list = fence->array("circles", Presence::Required)) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      JsonObjectReader c((*list)[i], jsonPointerChild(fence->pathOf("circles"), i), issues);
      if (!c.isObject()) continue;
      const auto inclusion = readInclusion(c);
      auto circle = c.object("circle", Presence::Required);
      if (!inclusion || !circle) continue;
      const nlohmann::json* center = circle->find("center", Presence::Required);
      const auto radius = circle->number("radius", Presence::Required);
      if (!center || !radius) continue;
      if (auto q = readCoordinate(*center, circle->pathOf("center"), frame, issues, false))
        g.circles.push_back({*inclusion, q->x_m, q->y_m, *radius});
    }
  }
  if (fence->has("breachReturn"))
    importer.note(fence->pathOf("breachReturn"), "breach return point not imported");
  if (!g.empty()) out.geofence = std::move(g);
}

void readRallyPoints(JsonObjectReader& root, const LocalFrame& frame, RouteImportResult& out,
                     MissionItemImporter& importer) {
  auto rally = root.object("rallyPoints", Presence::Optional);
  if (!rally) return;
  IssueList& issues = rally->issues();
  const auto version = rally->integer("version", Presence::Optional);
  if (!version || *version == 1) {
    importer.note(rally->path(),
                  "rallyPoints of version 1 (or without a version) ignored, as QGroundControl does");
    return;
  }
  if (*version != 2 && *version != 3)
    return issues.add(rally->pathOf("version"), "must be 2 or 3 (found " + std::to_string(*version) + ")");
  const nlohmann::json* list = rally->array("points", Presence::Required);
  if (!list) return;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string path = jsonPointerChild(rally->pathOf("points"), i);
    const nlohmann::json* coordinate = &(*list)[i];
    std::string coordinate_path = path;
    int mav_frame = kMavFrameGlobalRelativeAlt;  // version 2: altitudes relative to home
    if (*version == 3) {
      JsonObjectReader p((*list)[i], path, issues);
      if (!p.isObject()) continue;
      coordinate = p.find("coordinate", Presence::Required);
      const auto f = p.integer("frame", Presence::Required);
      if (!coordinate || !f) continue;
      coordinate_path = p.pathOf("coordinate");
      mav_frame = static_cast<int>(*f);
    }
    if (mav_frame != kMavFrameGlobal && mav_frame != kMavFrameGlobalRelativeAlt &&
        mav_frame != kMavFrameGlobalTerrainAlt) {
      issues.add(path, "frame " + std::to_string(mav_frame) + " is not supported (0, 3 or 10)");
      continue;
    }
    auto q = readCoordinate(*coordinate, coordinate_path, frame, issues, true, mav_frame == kMavFrameGlobal);
    if (!q) continue;
    if (mav_frame == kMavFrameGlobalTerrainAlt)
      importer.note(path, "rally altitude above terrain taken above home (no terrain data)");
    out.rally_points.push_back({*q, path});
  }
}

}  // namespace

RouteImportResult parsePlanText(std::string_view text, const RouteImportOptions& options) {
  IssueList issues;
  MissionItemImporter importer(issues, options.strict);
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
  if (!importer.home()) return finish();
  const LocalFrame frame(*importer.home());
  RouteImportResult zones;
  readGeoFence(root, frame, zones, importer);
  readRallyPoints(root, frame, zones, importer);
  RouteImportResult r = finish();
  r.geofence = std::move(zones.geofence);
  r.rally_points = std::move(zones.rally_points);
  return r;
}

}  // namespace pdm
