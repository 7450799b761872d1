// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/scenario_rules.h"

#include <cstdio>
#include <utility>

#include "io/json_object_reader.h"
#include "io/waypoint_limits.h"
#include "mission/plane_geometry.h"

namespace pdm::scenario_rules {
namespace {

std::string oneDecimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::vector<Vec2> corners(const FencePolygon& polygon) {
  std::vector<Vec2> v;
  for (const FencePoint& q : polygon.points) v.push_back({q.x_m, q.y_m});
  return v;
}

// A landing site (home, a rally point) must lie inside every inclusion zone and outside every exclusion
// zone: `report(kind, index, inside)` is called for each zone it breaks ("polygons" or "circles").
template <class Report>
void checkLandingSite(const Geofence& fence, Vec2 site, Report report) {
  for (std::size_t i = 0; i < fence.polygons.size(); ++i) {
    const bool inside = pointInPolygon(site, corners(fence.polygons[i]));
    if (inside != fence.polygons[i].inclusion) report("polygons", i, inside);
  }
  for (std::size_t i = 0; i < fence.circles.size(); ++i) {
    const FenceCircle& c = fence.circles[i];
    const bool inside = distance(site, {c.x_m, c.y_m}) < c.radius_m;
    if (inside != c.inclusion) report("circles", i, inside);
  }
}

}  // namespace

std::string duplicateId(int id, const std::string& first_path) {
  return "duplicate id " + std::to_string(id) + " (also " + first_path + ")";
}

std::string undefinedWaypoint(long long id) {
  return "waypoint " + std::to_string(id) + " is not defined";
}

std::string notALeg(long long from, long long to) {
  return std::to_string(from) + " -> " + std::to_string(to) +
         " is not a leg of initial_route (a consecutive pair of it)";
}

std::string efficiencyAboveNominal(double eta_nominal) {
  return "must be <= the vehicle's nominal motor efficiency eta_m_nominal " + formatNumber(eta_nominal) +
         " (a fault cannot improve a motor)";
}

std::string rallyIdIsWaypoints(int id) {
  return "id " + std::to_string(id) + " is a waypoint's: rally ids must differ from them";
}

std::string polygonTooFewPoints(std::size_t n) {
  return "a polygon needs at least 3 points (found " + std::to_string(n) + ")";
}

void checkAirspeed(const Waypoint& w, bool given, const VehicleParams& vehicle, double home_alt_amsl_m,
                   const std::string& path, IssueList& issues) {
  const AirspeedWindow window = waypointAirspeedWindow(vehicle, home_alt_amsl_m + w.z_m);
  const std::string which = given ? "" : "the vehicle's default airspeed " + oneDecimal(w.airspeed_mps) + " ";
  if (!window.aboveStall(w.airspeed_mps))
    issues.add(path, which + "must be > stall speed " + oneDecimal(window.stall_mps));
  else if (!window.belowMax(w.airspeed_mps))
    issues.add(path, which + "must be < twice the cruise speed (" + oneDecimal(window.max_mps) + ")");
}

void checkHomeInFence(const Geofence& fence, const std::string& fence_path, IssueList& issues) {
  checkLandingSite(fence, {0.0, 0.0}, [&](const char* kind, std::size_t i, bool inside) {
    issues.add(jsonPointerChild(jsonPointerChild(fence_path, kind), i),
               inside ? "home (0, 0) lies inside this exclusion zone"
                      : "home (0, 0) lies outside this inclusion zone");
  });
}

void checkRallyInFence(const Geofence& fence, const RallyPoint& p, const std::string& path,
                       IssueList& issues) {
  checkLandingSite(fence, {p.x_m, p.y_m}, [&](const char* kind, std::size_t zone, bool inside) {
    issues.add(path, "rally point " + std::to_string(p.id) + " lies " +
                         (inside ? "inside the exclusion zone " : "outside the inclusion zone ") +
                         "/geofence/" + kind + "/" + std::to_string(zone) +
                         ": a landing site must be clear of every no-fly zone");
  });
}

bool fencePolygonIsSimple(const FencePolygon& polygon) {
  return polygonIsSimple(corners(polygon));
}

void checkKinematic(const Scenario& s, const KinematicBlocks& present, IssueList& issues) {
  if (!s.kinematic) return;
  const std::string why = "not with the kinematic vehicle (a point on straight legs has no ";
  if (!present.planning) issues.add("/planning", "required with the kinematic vehicle (it holds the budget)");
  if (!s.faults.empty()) issues.add("/faults", why + "motors to fail): must be empty");
  const std::pair<bool, std::pair<const char*, const char*>> blocks[] = {
      {present.uncertainty, {"uncertainty", "states to be uncertain"}},
      {present.environment, {"environment", "wind or temperatures"}},
      {present.sensors, {"sensors", "sensors"}},
      {present.dm, {"dm", "mission loop"}},
      {present.truth, {"truth", "mission loop"}},
      {present.battery_health, {"battery_health", "battery"}},
      {present.geofence, {"geofence", "track to keep inside a fence"}},
      {present.rally_points, {"rally_points", "landing site but planning.end_id"}}};
  for (const auto& [given, block] : blocks)
    if (given) issues.add(jsonPointerChild("", block.first), why + block.second + ")");
  if (s.simulation.mode == SimulationMode::Stochastic)
    issues.add("/simulation/mode", why + "uncertainty): must be \"deterministic\"");
  const int end = s.kinematic->end_id;
  if (!s.waypoints.empty() && !s.findWaypoint(end)) issues.add("/planning/end_id", undefinedWaypoint(end));
  if (s.initial_route.size() >= 2 && s.initial_route.back() != end)
    issues.add(jsonPointerChild("/initial_route", s.initial_route.size() - 1),
               "must be " + std::to_string(end) + ": the route ends at planning.end_id");
}

}  // namespace pdm::scenario_rules
