// SPDX-License-Identifier: GPL-3.0-or-later
// QGC WPL 110 .waypoints (FORMATS.md section 2) as Mission Planner, QGroundControl and pymavlink read it:
// exactly 12 TAB-separated fields a line (pymavlink's int() rejects "16.0" in an integer field), row 0 the
// home position in AMSL, no comment or blank line (QGroundControl reads every line as an item).
#include <string>

#include "io/mav_command.h"
#include "io/number_text.h"
#include "io/route_export.h"

namespace pdm {
namespace {

constexpr int kLatLonDecimals = 8;  // 1e-8 deg is 1.1 mm
constexpr int kOtherDecimals = 6;   // as Mission Planner writes params and altitudes

struct Row {
  int current = 0;
  int frame = kMavFrameGlobalRelativeAlt;
  int command = kMavCmdNavWaypoint;
  double lat_deg = 0.0, lon_deg = 0.0, alt_m = 0.0;
};

void appendRow(std::string& out, int index, const Row& r) {
  // index, current, frame, command, p1..p4, lat, lon, alt, autocontinue
  out += integerText(index) + '\t' + integerText(r.current) + '\t' + integerText(r.frame) + '\t' +
         integerText(r.command);
  for (int i = 0; i < 4; ++i) out += '\t' + fixedNumber(0.0, kOtherDecimals);
  out += '\t' + fixedNumber(r.lat_deg, kLatLonDecimals) + '\t' + fixedNumber(r.lon_deg, kLatLonDecimals) +
         '\t' + fixedNumber(r.alt_m, kOtherDecimals) + '\t' + integerText(1) + '\n';
}

}  // namespace

std::string writeWaypointsFile(const RouteExport& e) {
  const std::vector<RoutePoint> points = routePoints(e);
  const GeoHome& home = e.scenario.home;
  std::string out = "QGC WPL 110\n";
  int index = 0;
  appendRow(out, index++,
            {1, kMavFrameGlobal, kMavCmdNavWaypoint, home.lat_deg, home.lon_deg, home.alt_amsl_m});
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const RoutePoint& p = points[i];
    appendRow(
        out, index++,
        {0, kMavFrameGlobalRelativeAlt, kMavCmdNavWaypoint, p.geo.lat_deg, p.geo.lon_deg, p.waypoint->z_m});
  }
  if (e.options.land)
    appendRow(out, index++, {0, kMavFrameGlobalRelativeAlt, kMavCmdNavLand, home.lat_deg, home.lon_deg, 0.0});
  else
    appendRow(out, index++, {0, kMavFrameMission, kMavCmdNavReturnToLaunch, 0.0, 0.0, 0.0});
  return out;
}

}  // namespace pdm
