// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/route_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "io/json_document.h"
#include "io/number_text.h"
#include "io/waypoint_limits.h"

namespace pdm {
namespace {

// Positions are kept to 0.1 mm: the files carry no more (8 decimals of a degree are 1.1 mm), and a
// scenario reads "x_m": 3800 rather than 3799.9999999998386.
double tenthMillimetre(double v) {
  return std::round(v * 1e4) / 1e4 + 0.0;
}  // + 0.0: no -0

}  // namespace

RouteImportResult importRouteFile(const std::filesystem::path& path, const RouteImportOptions& options) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".plan" && ext != ".waypoints") {
    RouteImportResult r;
    r.issues.push_back({"", "cannot tell the format from the extension \"" + ext +
                                "\": expected .plan (QGroundControl) or .waypoints (QGC WPL 110); pdm import also reads "
                                "orienteering instances, .txt (Tsiligirides / Chao) and .oplib"});
    return r;
  }
  IssueList issues;
  const auto text = readDocumentFile(path, issues);
  if (!text) {
    RouteImportResult r;
    r.issues = issues.take();
    return r;
  }
  return ext == ".plan" ? parsePlanText(*text, options) : parseWaypointsText(*text, options);
}

Scenario scenarioFromImport(const RouteImportResult& result, const ScenarioFromImportOptions& options,
                            std::vector<LoadIssue>* notes) {
  Scenario s;
  s.name = options.name;
  s.vehicle_ref = options.vehicle_ref;
  s.vehicle = options.vehicle;
  s.home = result.home.value_or(GeoHome{});
  Waypoint home;
  home.id = 1;
  home.name = "Home";
  home.airspeed_mps = options.vehicle.default_airspeed_mps;
  home.bank_deg = options.vehicle.default_bank_deg;
  home.reward = 0.0;
  s.waypoints.push_back(home);
  s.initial_route.push_back(1);
  int id = 2;
  for (const ImportedWaypoint& iw : result.waypoints) {
    Waypoint w;
    w.id = id++;
    w.name = "WP " + std::to_string(iw.sequence);
    w.x_m = tenthMillimetre(iw.position.x_m);
    w.y_m = tenthMillimetre(iw.position.y_m);
    w.z_m = tenthMillimetre(iw.position.z_m);
    w.airspeed_mps = options.vehicle.default_airspeed_mps;
    if (iw.airspeed_mps) {
      const AirspeedWindow window = waypointAirspeedWindow(options.vehicle, s.home.alt_amsl_m + w.z_m);
      if (window.aboveStall(*iw.airspeed_mps) && window.belowMax(*iw.airspeed_mps))
        w.airspeed_mps = *iw.airspeed_mps;
      else if (notes)
        notes->push_back(
            {iw.airspeed_source, "speed " + shortestNumber(*iw.airspeed_mps) + " m/s is outside what " +
                                     "the vehicle flies at " + iw.source + " (stall " +
                                     fixedNumber(window.stall_mps, 1) + ", twice cruise " +
                                     fixedNumber(window.max_mps, 1) + "): waypoint " + std::to_string(w.id) +
                                     " keeps the default " + shortestNumber(w.airspeed_mps) + " m/s"});
    }
    w.bank_deg = options.vehicle.default_bank_deg;
    w.reward = options.reward;
    s.waypoints.push_back(w);
    s.initial_route.push_back(w.id);
  }
  s.initial_route.push_back(1);
  if (result.geofence) {
    Geofence fence = *result.geofence;
    for (FencePolygon& p : fence.polygons)
      for (FencePoint& q : p.points) q = {tenthMillimetre(q.x_m), tenthMillimetre(q.y_m)};
    for (FenceCircle& c : fence.circles) {
      c.x_m = tenthMillimetre(c.x_m);
      c.y_m = tenthMillimetre(c.y_m);
      c.radius_m = tenthMillimetre(c.radius_m);
    }
    s.geofence = std::move(fence);
  }
  int rally_id = ((id - 1) / 100 + 1) * 100 + 1;  // id - 1: the last waypoint id
  for (std::size_t i = 0; i < result.rally_points.size(); ++i) {
    const ImportedRallyPoint& r = result.rally_points[i];
    s.rally_points.push_back({rally_id++, "Rally " + std::to_string(i + 1), tenthMillimetre(r.position.x_m),
                              tenthMillimetre(r.position.y_m), tenthMillimetre(r.position.z_m)});
  }
  return s;
}

}  // namespace pdm
