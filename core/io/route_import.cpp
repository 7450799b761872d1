// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/route_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "io/json_document.h"

namespace pdm {
namespace {

// Positions are kept to 0.1 mm: the files carry no more (8 decimals of a degree are 1.1 mm), and a
// scenario reads "x_m": 3800 rather than 3799.9999999998386.
double tenthMillimetre(double v) {
  return std::round(v * 1e4) / 1e4 + 0.0;
}  // + 0.0: no -0

}  // namespace

RouteImportResult importRouteFile(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".plan" && ext != ".waypoints") {
    RouteImportResult r;
    r.issues.push_back({"", "cannot tell the format from the extension \"" + ext +
                                "\": expected .plan (QGroundControl) or .waypoints (QGC WPL 110)"});
    return r;
  }
  IssueList issues;
  const auto text = readDocumentFile(path, issues);
  if (!text) {
    RouteImportResult r;
    r.issues = issues.take();
    return r;
  }
  return ext == ".plan" ? parsePlanText(*text) : parseWaypointsText(*text);
}

Scenario scenarioFromImport(const RouteImportResult& result, const ScenarioFromImportOptions& options) {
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
    w.bank_deg = options.vehicle.default_bank_deg;
    w.reward = options.reward;
    s.waypoints.push_back(w);
    s.initial_route.push_back(w.id);
  }
  s.initial_route.push_back(1);
  return s;
}

}  // namespace pdm
