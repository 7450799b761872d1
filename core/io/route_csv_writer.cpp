// SPDX-License-Identifier: GPL-3.0-or-later
// The route as CSV (docs/formats.md#route-files-in-the-station-file-menu): one row per entry of the route in order, final home included,
// with the simulator's predicted arrival time, SoC and motor temperature (empty when not predicted or not
// reached). RFC 4180 quoting for names; '.' decimal point whatever the locale.
#include <string>
#include <string_view>

#include "io/number_text.h"
#include "io/route_export.h"

namespace pdm {
namespace {

std::string csvField(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string optionalNumber(const WaypointArrival* a, std::optional<double> WaypointArrival::*field) {
  if (!a || !(a->*field)) return "";
  return shortestNumber(*(a->*field));
}

}  // namespace

std::string writeRouteCsv(const RouteExport& e) {
  std::string out = std::string(kRouteCsvHeader) + "\n";
  for (const RoutePoint& p : routePoints(e)) {
    const Waypoint& w = p.waypoint;
    out += integerText(w.id) + ',' + csvField(w.name) + ',' + shortestNumber(w.x_m) + ',' +
           shortestNumber(w.y_m) + ',' + shortestNumber(w.z_m) + ',' + fixedNumber(p.geo.lat_deg, 8) + ',' +
           fixedNumber(p.geo.lon_deg, 8) + ',' + shortestNumber(w.z_m) + ',' +
           shortestNumber(w.airspeed_mps) + ',' + shortestNumber(p.rally ? 0.0 : w.reward) + ',' +
           optionalNumber(p.arrival, &WaypointArrival::t_s) + ',' +
           optionalNumber(p.arrival, &WaypointArrival::soc) + ',' +
           optionalNumber(p.arrival, &WaypointArrival::motor_temp_c) + '\n';
  }
  return out;
}

}  // namespace pdm
