// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/route_export.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <system_error>
#include <utility>

#include "io/atomic_file_write.h"
#include "mission/route_target.h"

namespace pdm {
namespace {

constexpr std::array<std::pair<RouteFormat, std::string_view>, 5> kFormatNames{{
    {RouteFormat::QgcPlan, "plan"},
    {RouteFormat::Waypoints, "waypoints"},
    {RouteFormat::Kml, "kml"},
    {RouteFormat::GeoJson, "geojson"},
    {RouteFormat::Csv, "csv"},
}};

std::string lowerAscii(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

std::string_view routeFormatName(RouteFormat format) {
  for (const auto& [f, name] : kFormatNames)
    if (f == format) return name;
  return "";
}

std::optional<RouteFormat> routeFormatFromName(std::string_view name) {
  const std::string lower = lowerAscii(std::string(name));
  for (const auto& [f, n] : kFormatNames)
    if (lower == n) return f;
  return std::nullopt;
}

std::string_view firmwareName(Firmware firmware) {
  return firmware == Firmware::Px4 ? "px4" : "ardupilot";
}

std::optional<Firmware> firmwareFromName(std::string_view name) {
  for (Firmware f : {Firmware::ArduPilot, Firmware::Px4})
    if (name == firmwareName(f)) return f;
  return std::nullopt;
}

std::optional<RouteFormat> formatFromPath(const std::filesystem::path& path) {
  const std::string ext = lowerAscii(path.extension().string());
  if (ext == ".json") return RouteFormat::GeoJson;
  if (ext.size() < 2) return std::nullopt;
  return routeFormatFromName(std::string_view(ext).substr(1));
}

std::optional<std::string> routeExportProblem(const RouteExport& e) {
  const Scenario& s = e.scenario;
  if (e.route.empty()) return std::string("the route is empty");
  for (std::size_t i = 0; i < e.route.size(); ++i) {
    const int id = e.route[i];
    if (s.findRallyPoint(id) && i + 1 < e.route.size())
      return "rally point " + std::to_string(id) + " can only end the route (the aircraft lands there)";
    if (!s.findWaypoint(id) && !s.findRallyPoint(id))
      return "the route names waypoint " + std::to_string(id) + ", which the scenario does not define";
  }
  if (e.route.back() != 1 && !s.findRallyPoint(e.route.back()))
    return std::string("the route must end at home (waypoint 1) or at a rally point");
  if (!e.arrivals.empty() && e.arrivals.size() != e.route.size())
    return "arrivals hold " + std::to_string(e.arrivals.size()) + " entries for a route of " +
           std::to_string(e.route.size());
  if (!e.detours.empty() && e.detours.size() != e.route.size())
    return "detours hold " + std::to_string(e.detours.size()) + " entries for a route of " +
           std::to_string(e.route.size());
  if (!(std::abs(s.home.lat_deg) <= 90.0) || !std::isfinite(s.home.lon_deg) ||
      !std::isfinite(s.home.alt_amsl_m))
    return std::string("home must have a latitude in [-90, 90] and a finite longitude and altitude");
  for (int id : e.route) {
    const Waypoint w = *routeTarget(s, id);
    if (!std::isfinite(w.x_m) || !std::isfinite(w.y_m) || !std::isfinite(w.z_m))
      return "waypoint " + std::to_string(id) + " has a non-finite position";
  }
  return std::nullopt;
}

std::vector<RoutePoint> routePoints(const RouteExport& e) {
  const LocalFrame frame(e.scenario.home);
  std::vector<RoutePoint> points;
  points.reserve(e.route.size());
  for (std::size_t i = 0; i < e.route.size(); ++i) {
    RoutePoint p;
    p.waypoint = *routeTarget(e.scenario, e.route[i]);
    p.rally = e.scenario.findRallyPoint(e.route[i]) != nullptr;
    p.geo = frame.toGeodetic(p.waypoint.x_m, p.waypoint.y_m, p.waypoint.z_m);
    if (!e.arrivals.empty()) p.arrival = &e.arrivals[i];
    points.push_back(p);
  }
  return points;
}

std::vector<RoutePoint> trackPoints(const RouteExport& e) {
  const LocalFrame frame(e.scenario.home);
  std::vector<RoutePoint> out;
  const std::vector<RoutePoint> points = routePoints(e);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!e.detours.empty()) {
      for (const LocalPoint& d : e.detours[i]) {
        RoutePoint p;
        p.waypoint = points[i].waypoint;
        p.waypoint.id = 0;
        p.waypoint.name.clear();
        p.waypoint.reward = 0.0;
        p.waypoint.x_m = d.x_m;
        p.waypoint.y_m = d.y_m;
        p.waypoint.z_m = d.z_m;
        p.geo = frame.toGeodetic(d.x_m, d.y_m, d.z_m);
        p.detour = true;
        out.push_back(p);
      }
    }
    out.push_back(points[i]);
  }
  return out;
}

std::string_view routeEndName(const RouteExport& e) {
  if (!e.route.empty() && e.scenario.findRallyPoint(e.route.back())) return "land_at_rally";
  return e.options.land ? "land" : "return_to_launch";
}

std::vector<MissionStep> missionSteps(const RouteExport& e) {
  const LocalFrame frame(e.scenario.home);
  const std::vector<RoutePoint> points = routePoints(e);
  std::vector<MissionStep> steps;
  double speed = -1.0;  // the aircraft's commanded airspeed is not known before the first item
  auto legInto = [&](std::size_t i) {
    // Every leg flies at its target's airspeed (docs/simulator.md#forces-power-and-current), its detour points too.
    if (points[i].waypoint.airspeed_mps != speed) {
      speed = points[i].waypoint.airspeed_mps;
      steps.push_back({MissionStep::Kind::ChangeSpeed, speed, {}, 0.0});
    }
    if (e.detours.empty()) return;
    for (const LocalPoint& d : e.detours[i])
      steps.push_back({MissionStep::Kind::Waypoint, 0.0, frame.toGeodetic(d.x_m, d.y_m, d.z_m), d.z_m});
  };
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    legInto(i);
    steps.push_back({MissionStep::Kind::Waypoint, 0.0, points[i].geo, points[i].waypoint.z_m});
  }
  const RoutePoint& last = points.back();
  const GeoHome& home = e.scenario.home;
  if (last.rally) {
    legInto(points.size() - 1);
    steps.push_back({MissionStep::Kind::Land, 0.0, last.geo, last.waypoint.z_m});
  } else if (e.options.land) {
    legInto(points.size() - 1);
    steps.push_back({MissionStep::Kind::Land, 0.0, {home.lat_deg, home.lon_deg, home.alt_amsl_m}, 0.0});
  } else {
    legInto(points.size() - 1);
    steps.push_back({MissionStep::Kind::ReturnToLaunch, 0.0, {}, 0.0});
  }
  return steps;
}

std::string writeRouteText(const RouteExport& e) {
  switch (e.options.format) {
    case RouteFormat::QgcPlan:
      return writeQgcPlan(e);
    case RouteFormat::Waypoints:
      return writeWaypointsFile(e);
    case RouteFormat::Kml:
      return writeKml(e);
    case RouteFormat::GeoJson:
      return writeGeoJson(e);
    case RouteFormat::Csv:
      return writeRouteCsv(e);
  }
  return {};
}

bool saveRouteFile(const RouteExport& e, const std::filesystem::path& path, std::string* error) {
  if (auto problem = routeExportProblem(e)) {
    if (error) *error = *problem;
    return false;
  }
  const auto failure = writeFileAtomically(writeRouteText(e), path);
  if (!failure) return true;
  if (error) {
    // A missing directory is the usual cause; naming it reads better than the temporary file's name.
    std::error_code ignored;
    *error = failure->step == AtomicWriteFailure::Step::Create
                 ? "cannot create a file in " + std::filesystem::absolute(path, ignored).parent_path().string()
                 : failure->message;
  }
  return false;
}

}  // namespace pdm
