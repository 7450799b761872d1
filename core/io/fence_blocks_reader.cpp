// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/fence_blocks_reader.h"

#include <map>

#include "io/scenario_rules.h"
#include "io/waypoint_limits.h"

namespace pdm {
namespace {

namespace rules = scenario_rules;
constexpr Presence kReq = Presence::Required;
constexpr Presence kOpt = Presence::Optional;

std::optional<bool> readInclusion(JsonObjectReader& r) {
  const nlohmann::json* v = r.find("inclusion", kReq);
  if (!v) return std::nullopt;
  if (!v->is_boolean()) {
    r.issues().add(r.pathOf("inclusion"),
                   std::string("must be true or false (found ") + v->type_name() + ")");
    return std::nullopt;
  }
  return v->get<bool>();
}

std::optional<FencePolygon> readPolygon(const nlohmann::json& j, const std::string& path, IssueList& issues) {
  JsonObjectReader r(j, path, issues);
  if (!r.isObject()) return std::nullopt;
  const std::size_t before = issues.size();
  FencePolygon p;
  if (auto inclusion = readInclusion(r)) p.inclusion = *inclusion;
  if (const nlohmann::json* list = r.array("points", kReq)) {
    const std::string list_path = r.pathOf("points");
    for (std::size_t i = 0; i < list->size(); ++i) {
      JsonObjectReader pr((*list)[i], jsonPointerChild(list_path, i), issues);
      if (!pr.isObject()) continue;
      FencePoint q;
      if (auto x = pr.number("x_m", kReq, kWaypointXYRange_m)) q.x_m = *x;
      if (auto y = pr.number("y_m", kReq, kWaypointXYRange_m)) q.y_m = *y;
      pr.finish();
      p.points.push_back(q);
    }
    if (list->size() < 3) {
      issues.add(list_path, rules::polygonTooFewPoints(list->size()));
    } else if (issues.size() == before && !rules::fencePolygonIsSimple(p)) {
      issues.add(list_path, rules::kPolygonNotSimple);
    }
  }
  r.finish();
  if (issues.size() != before) return std::nullopt;
  return p;
}

std::optional<FenceCircle> readCircle(const nlohmann::json& j, const std::string& path, IssueList& issues) {
  JsonObjectReader r(j, path, issues);
  if (!r.isObject()) return std::nullopt;
  const std::size_t before = issues.size();
  FenceCircle c;
  if (auto inclusion = readInclusion(r)) c.inclusion = *inclusion;
  if (auto x = r.number("x_m", kReq, kWaypointXYRange_m)) c.x_m = *x;
  if (auto y = r.number("y_m", kReq, kWaypointXYRange_m)) c.y_m = *y;
  if (auto radius = r.number("radius_m", kReq, rules::kCircleRadius_m)) c.radius_m = *radius;
  r.finish();
  if (issues.size() != before) return std::nullopt;
  return c;
}

}  // namespace

void readGeofence(JsonObjectReader& root, Scenario& s) {
  auto r = root.object("geofence", kOpt);
  if (!r) return;
  IssueList& issues = r->issues();
  const std::size_t before = issues.size();
  Geofence fence;
  if (auto m = r->number("margin_m", kOpt, rules::kFenceMargin_m)) fence.margin_m = *m;
  if (const nlohmann::json* list = r->array("polygons", kOpt)) {
    const std::string path = r->pathOf("polygons");
    for (std::size_t i = 0; i < list->size(); ++i)
      if (auto p = readPolygon((*list)[i], jsonPointerChild(path, i), issues))
        fence.polygons.push_back(std::move(*p));
  }
  if (const nlohmann::json* list = r->array("circles", kOpt)) {
    const std::string path = r->pathOf("circles");
    for (std::size_t i = 0; i < list->size(); ++i)
      if (auto c = readCircle((*list)[i], jsonPointerChild(path, i), issues)) fence.circles.push_back(*c);
  }
  r->finish();
  if (issues.size() != before) return;
  rules::checkHomeInFence(fence, r->path(), issues);
  s.geofence = std::move(fence);
}

void readRallyPoints(JsonObjectReader& root, const std::set<int>& waypoint_ids, Scenario& s) {
  const nlohmann::json* list = root.array("rally_points", kOpt);
  if (!list) return;
  IssueList& issues = root.issues();
  const std::string list_path = root.pathOf("rally_points");
  std::map<int, std::size_t> first_index;
  for (std::size_t i = 0; i < list->size(); ++i) {
    JsonObjectReader r((*list)[i], jsonPointerChild(list_path, i), issues);
    if (!r.isObject()) continue;
    RallyPoint p;
    if (auto id = r.integer("id", kReq, rules::kId)) {
      p.id = static_cast<int>(*id);
      if (waypoint_ids.count(p.id))
        issues.add(r.pathOf("id"), rules::rallyIdIsWaypoints(p.id));
      else if (auto [it, fresh] = first_index.emplace(p.id, i); !fresh)
        issues.add(r.pathOf("id"), rules::duplicateId(p.id, jsonPointerChild(list_path, it->second)));
    }
    if (auto name = r.string("name", kOpt)) p.name = *name;
    if (auto x = r.number("x_m", kReq, kWaypointXYRange_m)) p.x_m = *x;
    if (auto y = r.number("y_m", kReq, kWaypointXYRange_m)) p.y_m = *y;
    if (auto z = r.number("z_m", kReq, kWaypointZRange_m)) p.z_m = *z;
    r.finish();
    if (s.geofence) rules::checkRallyInFence(*s.geofence, p, jsonPointerChild(list_path, i), issues);
    s.rally_points.push_back(std::move(p));
  }
}

}  // namespace pdm
