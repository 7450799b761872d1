// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/fence_blocks_reader.h"

#include <climits>
#include <map>

#include "io/waypoint_limits.h"
#include "mission/plane_geometry.h"

namespace pdm {
namespace {

using R = ValueRange;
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
      issues.add(list_path, "a polygon needs at least 3 points (found " + std::to_string(list->size()) + ")");
    } else if (issues.size() == before) {
      std::vector<Vec2> v;
      for (const FencePoint& q : p.points) v.push_back({q.x_m, q.y_m});
      if (!polygonIsSimple(v))
        issues.add(list_path,
                   "the polygon's edges cross or fold back (or it has no area): give a simple polygon");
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
  if (auto radius = r.number("radius_m", kReq, R::open(0.0, 1e6))) c.radius_m = *radius;
  r.finish();
  if (issues.size() != before) return std::nullopt;
  return c;
}

// A landing site (home, a rally point) must lie inside every inclusion zone and outside every exclusion
// zone: `report(kind, index, inside)` is called for each zone it breaks ("polygons" or "circles").
template <class Report>
void checkLandingSite(const Geofence& fence, Vec2 site, Report report) {
  for (std::size_t i = 0; i < fence.polygons.size(); ++i) {
    std::vector<Vec2> v;
    for (const FencePoint& q : fence.polygons[i].points) v.push_back({q.x_m, q.y_m});
    const bool inside = pointInPolygon(site, v);
    if (inside != fence.polygons[i].inclusion) report("polygons", i, inside);
  }
  for (std::size_t i = 0; i < fence.circles.size(); ++i) {
    const FenceCircle& c = fence.circles[i];
    const bool inside = distance(site, {c.x_m, c.y_m}) < c.radius_m;
    if (inside != c.inclusion) report("circles", i, inside);
  }
}

// Home takes off and lands: the issue is the zone's.
void checkHome(const Geofence& fence, const std::string& path, IssueList& issues) {
  checkLandingSite(fence, {0.0, 0.0}, [&](const char* kind, std::size_t i, bool inside) {
    issues.add(jsonPointerChild(jsonPointerChild(path, kind), i),
               inside ? "home (0, 0) lies inside this exclusion zone"
                      : "home (0, 0) lies outside this inclusion zone");
  });
}

}  // namespace

void readGeofence(JsonObjectReader& root, Scenario& s) {
  auto r = root.object("geofence", kOpt);
  if (!r) return;
  IssueList& issues = r->issues();
  const std::size_t before = issues.size();
  Geofence fence;
  if (auto m = r->number("margin_m", kOpt, R::closed(0.0, 1e5))) fence.margin_m = *m;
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
  checkHome(fence, r->path(), issues);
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
    if (auto id = r.integer("id", kReq, R::closed(1.0, INT_MAX))) {
      p.id = static_cast<int>(*id);
      if (waypoint_ids.count(p.id))
        issues.add(r.pathOf("id"),
                   "id " + std::to_string(p.id) + " is a waypoint's: rally ids must differ from them");
      else if (auto [it, fresh] = first_index.emplace(p.id, i); !fresh)
        issues.add(r.pathOf("id"), "duplicate id " + std::to_string(p.id) + " (also " +
                                       jsonPointerChild(list_path, it->second) + ")");
    }
    if (auto name = r.string("name", kOpt)) p.name = *name;
    if (auto x = r.number("x_m", kReq, kWaypointXYRange_m)) p.x_m = *x;
    if (auto y = r.number("y_m", kReq, kWaypointXYRange_m)) p.y_m = *y;
    if (auto z = r.number("z_m", kReq, kWaypointZRange_m)) p.z_m = *z;
    r.finish();
    // A landing site in a no-fly zone (or outside an inclusion zone) is refused, as home there is; one
    // only within the margin is a warning of `validate` (mission/fence_warnings.h).
    if (s.geofence)
      checkLandingSite(*s.geofence, {p.x_m, p.y_m}, [&](const char* kind, std::size_t zone, bool inside) {
        issues.add(jsonPointerChild(list_path, i),
                   "rally point " + std::to_string(p.id) + " lies " +
                       (inside ? "inside the exclusion zone " : "outside the inclusion zone ") +
                       "/geofence/" + kind + "/" + std::to_string(zone) +
                       ": a landing site must be clear of every no-fly zone");
      });
    s.rally_points.push_back(std::move(p));
  }
}

}  // namespace pdm
