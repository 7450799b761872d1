// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/fence_blocks_writer.h"

#include "io/json_pretty_writer.h"

namespace pdm {

using J = nlohmann::ordered_json;

J geofenceJson(const Geofence& fence) {
  J polygons = J::array();
  for (const FencePolygon& p : fence.polygons) {
    J points = J::array();
    for (const FencePoint& q : p.points)
      points.push_back({{"x_m", jsonNumber(q.x_m)}, {"y_m", jsonNumber(q.y_m)}});
    polygons.push_back({{"inclusion", p.inclusion}, {"points", std::move(points)}});
  }
  J circles = J::array();
  for (const FenceCircle& c : fence.circles)
    circles.push_back({{"inclusion", c.inclusion},
                       {"x_m", jsonNumber(c.x_m)},
                       {"y_m", jsonNumber(c.y_m)},
                       {"radius_m", jsonNumber(c.radius_m)}});
  J j = J::object();
  j["margin_m"] = jsonNumber(fence.margin_m);
  j["polygons"] = std::move(polygons);
  j["circles"] = std::move(circles);
  return j;
}

J rallyPointsJson(const std::vector<RallyPoint>& points) {
  J list = J::array();
  for (const RallyPoint& p : points) {
    J j = J::object();
    j["id"] = p.id;
    if (!p.name.empty()) j["name"] = p.name;
    j["x_m"] = jsonNumber(p.x_m);
    j["y_m"] = jsonNumber(p.y_m);
    j["z_m"] = jsonNumber(p.z_m);
    list.push_back(std::move(j));
  }
  return list;
}

}  // namespace pdm
