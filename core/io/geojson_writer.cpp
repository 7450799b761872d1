// SPDX-License-Identifier: GPL-3.0-or-later
// GeoJSON (RFC 7946; docs/formats.md#route-files-in-the-station-file-menu): positions [lon, lat] only, because a third coordinate means
// height above the WGS84 ellipsoid there; altitudes AMSL and relative to home go in `properties`.
#include <nlohmann/json.hpp>

#include <set>

#include "io/route_export.h"

namespace pdm {
namespace {

using Json = nlohmann::ordered_json;

Json position(const GeodeticPoint& g) {
  return Json::array({g.lon_deg, g.lat_deg});
}

Json optionalNumber(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

}  // namespace

std::string writeGeoJson(const RouteExport& e) {
  const std::vector<RoutePoint> points = routePoints(e);
  Json features = Json::array();

  Json line = Json::array(), amsl = Json::array(), rel = Json::array();
  for (const RoutePoint& p : trackPoints(e)) {
    line.push_back(position(p.geo));
    amsl.push_back(p.geo.alt_amsl_m);
    rel.push_back(p.waypoint.z_m);
  }
  Json route_props;
  route_props["kind"] = "route";
  route_props["name"] = e.scenario.name;
  route_props["route"] = e.route;
  route_props["end"] = routeEndName(e);
  route_props["alt_amsl_m"] = amsl;  // one per position, in order
  route_props["alt_rel_m"] = rel;
  route_props["home"] = {{"lat_deg", e.scenario.home.lat_deg},
                         {"lon_deg", e.scenario.home.lon_deg},
                         {"alt_amsl_m", e.scenario.home.alt_amsl_m}};
  features.push_back({{"type", "Feature"},
                      {"geometry", {{"type", "LineString"}, {"coordinates", line}}},
                      {"properties", route_props}});

  std::set<int> written;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const RoutePoint& p = points[i];
    const Waypoint& w = p.waypoint;
    if (!written.insert(w.id).second) continue;
    Json props;
    props["kind"] = p.rally ? "rally_point" : "waypoint";
    props["id"] = w.id;
    props["name"] = w.name;
    props["sequence"] = i;  // position in the route, from 0
    props["reward"] = p.rally ? 0.0 : w.reward;
    props["alt_amsl_m"] = p.geo.alt_amsl_m;
    props["alt_rel_m"] = w.z_m;
    props["airspeed_mps"] = w.airspeed_mps;
    if (p.arrival) {
      props["arrival_t_s"] = optionalNumber(p.arrival->t_s);
      props["soc"] = optionalNumber(p.arrival->soc);
      props["motor_temp_c"] = optionalNumber(p.arrival->motor_temp_c);
    }
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "Point"}, {"coordinates", position(p.geo)}}},
                        {"properties", props}});
  }

  Json doc;
  doc["type"] = "FeatureCollection";
  doc["features"] = features;
  return doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace pdm
