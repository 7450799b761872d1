// SPDX-License-Identifier: GPL-3.0-or-later
// QGroundControl .plan (FORMATS.md section 2), the keys QGroundControl's PlanMasterController,
// MissionController and SimpleMissionItem loaders require, with the types they check.
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <limits>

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

}  // namespace

std::string writeQgcPlan(const RouteExport& e) {
  const std::vector<RoutePoint> points = routePoints(e);
  const GeoHome& home = e.scenario.home;

  Json items = Json::array();
  int sequence = 1;  // 0 is the planned home position
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const RoutePoint& p = points[i];
    // hold 0 s, default acceptance and pass radius, no yaw (a fixed wing cannot hold one)
    items.push_back(item(sequence++, kMavCmdNavWaypoint, kMavFrameGlobalRelativeAlt,
                         {0, 0, 0, kNaN, p.geo.lat_deg, p.geo.lon_deg, p.waypoint->z_m}, true));
  }
  if (e.options.land) {
    items.push_back(item(sequence++, kMavCmdNavLand, kMavFrameGlobalRelativeAlt,
                         {0, 0, 0, kNaN, home.lat_deg, home.lon_deg, 0.0}, true));
  } else {
    items.push_back(
        item(sequence++, kMavCmdNavReturnToLaunch, kMavFrameMission, {0, 0, 0, 0, 0, 0, 0}, false));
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
  plan["geoFence"] = Json{{"version", 2}, {"circles", Json::array()}, {"polygons", Json::array()}};
  plan["rallyPoints"] = Json{{"version", 2}, {"points", Json::array()}};
  return plan.dump(4, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace pdm
