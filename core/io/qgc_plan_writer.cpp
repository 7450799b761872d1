// SPDX-License-Identifier: GPL-3.0-or-later
// QGroundControl .plan (docs/formats.md#route-files-in-the-station-file-menu), the keys QGroundControl's PlanMasterController,
// MissionController and SimpleMissionItem loaders require, with the types they check.
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <limits>

#include "io/geodesy.h"
#include "io/mav_command.h"
#include "io/route_export.h"

namespace pdm {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// QGroundControl's default; a fixed-wing plan carries the key but never uses it.
constexpr double kHoverSpeed_mps = 5.0;
constexpr int kAltitudeModeRelative = 1;  // QGroundControlQmlGlobal::AltitudeModeRelative
constexpr int kVehicleTypeFixedWing = 1;  // MAV_TYPE_FIXED_WING

// NaN and infinities have no JSON form; QGroundControl writes and reads them as null.
Json numberOrNull(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json item(int sequence, int command, int frame, const std::array<double, 7>& params, bool with_altitude) {
  Json j;
  j["type"] = "SimpleItem";
  j["command"] = command;
  j["frame"] = frame;
  Json p = Json::array();
  for (double v : params) p.push_back(numberOrNull(v));
  j["params"] = p;
  j["autoContinue"] = true;
  j["doJumpId"] = sequence;
  if (with_altitude) {
    // All three or none: SimpleMissionItem::load rejects a partial set.
    j["AltitudeMode"] = kAltitudeModeRelative;
    j["Altitude"] = params[6];
    j["AMSLAltAboveTerrain"] = nullptr;
  }
  return j;
}

// geoFence version 2 and rallyPoints version 2 as QGroundControl's GeoFenceController and
// RallyPointController save them (rally altitudes relative to home).
Json geoFenceJson(const Scenario& s) {
  Json polygons = Json::array(), circles = Json::array();
  if (s.geofence) {
    const LocalFrame frame(s.home);
    for (const FencePolygon& p : s.geofence->polygons) {
      Json vertices = Json::array();
      for (const FencePoint& q : p.points) {
        const GeodeticPoint g = frame.toGeodetic(q.x_m, q.y_m, 0.0);
        vertices.push_back(Json::array({g.lat_deg, g.lon_deg}));
      }
      polygons.push_back({{"inclusion", p.inclusion}, {"polygon", vertices}, {"version", 1}});
    }
    for (const FenceCircle& c : s.geofence->circles) {
      const GeodeticPoint g = frame.toGeodetic(c.x_m, c.y_m, 0.0);
      circles.push_back(
          {{"circle", {{"center", Json::array({g.lat_deg, g.lon_deg})}, {"radius", c.radius_m}}},
           {"inclusion", c.inclusion},
           {"version", 1}});
    }
  }
  return Json{{"circles", circles}, {"polygons", polygons}, {"version", 2}};
}

Json rallyPointsJson(const Scenario& s) {
  Json points = Json::array();
  const LocalFrame frame(s.home);
  for (const RallyPoint& r : s.rally_points) {
    const GeodeticPoint g = frame.toGeodetic(r.x_m, r.y_m, r.z_m);
    points.push_back(Json::array({g.lat_deg, g.lon_deg, r.z_m}));
  }
  return Json{{"points", points}, {"version", 2}};
}

}  // namespace

std::string writeQgcPlan(const RouteExport& e) {
  const GeoHome& home = e.scenario.home;
  Json items = Json::array();
  int sequence = 1;  // 0 is the planned home position
  for (const MissionStep& step : missionSteps(e)) {
    switch (step.kind) {
      case MissionStep::Kind::ChangeSpeed:
        // speed type airspeed, the speed, throttle unchanged (-1); no position (frame 2)
        items.push_back(item(sequence++, kMavCmdDoChangeSpeed, kMavFrameMission,
                             {kSpeedTypeAirspeed, step.airspeed_mps, -1, 0, 0, 0, 0}, false));
        break;
      case MissionStep::Kind::Waypoint:
        // hold 0 s, default acceptance and pass radius, no yaw (a fixed wing cannot hold one)
        items.push_back(item(sequence++, kMavCmdNavWaypoint, kMavFrameGlobalRelativeAlt,
                             {0, 0, 0, kNaN, step.geo.lat_deg, step.geo.lon_deg, step.alt_rel_m}, true));
        break;
      case MissionStep::Kind::Land:
        items.push_back(item(sequence++, kMavCmdNavLand, kMavFrameGlobalRelativeAlt,
                             {0, 0, 0, kNaN, step.geo.lat_deg, step.geo.lon_deg, step.alt_rel_m}, true));
        break;
      case MissionStep::Kind::ReturnToLaunch:
        items.push_back(
            item(sequence++, kMavCmdNavReturnToLaunch, kMavFrameMission, {0, 0, 0, 0, 0, 0, 0}, false));
        break;
    }
  }

  const double cruise =
      e.options.cruise_speed_mps > 0 ? e.options.cruise_speed_mps : e.scenario.vehicle.cruise_speed_mps;
  Json mission;
  mission["version"] = 2;
  mission["firmwareType"] = static_cast<int>(e.options.firmware);
  mission["vehicleType"] = kVehicleTypeFixedWing;
  mission["cruiseSpeed"] = cruise;
  mission["hoverSpeed"] = kHoverSpeed_mps;
  mission["globalPlanAltitudeMode"] = kAltitudeModeRelative;
  mission["plannedHomePosition"] = Json::array({home.lat_deg, home.lon_deg, home.alt_amsl_m});
  mission["items"] = items;

  Json plan;
  plan["fileType"] = "Plan";
  plan["version"] = 1;
  plan["groundStation"] = e.options.ground_station;
  plan["mission"] = mission;
  plan["geoFence"] = geoFenceJson(e.scenario);
  plan["rallyPoints"] = rallyPointsJson(e.scenario);
  return plan.dump(4, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace pdm
