// SPDX-License-Identifier: GPL-3.0-or-later
// QGC WPL 110 .waypoints (docs/formats.md#route-files-in-the-station-file-menu) as Mission Planner, QGroundControl and pymavlink read it:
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
  double p1 = 0.0, p2 = 0.0, p3 = 0.0;
};

void appendRow(std::string& out, int index, const Row& r) {
  // index, current, frame, command, p1..p4, lat, lon, alt, autocontinue
  out += integerText(index) + '\t' + integerText(r.current) + '\t' + integerText(r.frame) + '\t' +
         integerText(r.command);
  for (double p : {r.p1, r.p2, r.p3, 0.0}) out += '\t' + fixedNumber(p, kOtherDecimals);
  out += '\t' + fixedNumber(r.lat_deg, kLatLonDecimals) + '\t' + fixedNumber(r.lon_deg, kLatLonDecimals) +
         '\t' + fixedNumber(r.alt_m, kOtherDecimals) + '\t' + integerText(1) + '\n';
}

}  // namespace

std::string writeWaypointsFile(const RouteExport& e) {
  const GeoHome& home = e.scenario.home;
  std::string out = "QGC WPL 110\n";
  int index = 0;
  appendRow(out, index++,
            {1, kMavFrameGlobal, kMavCmdNavWaypoint, home.lat_deg, home.lon_deg, home.alt_amsl_m});
  for (const MissionStep& step : missionSteps(e)) {
    switch (step.kind) {
      case MissionStep::Kind::ChangeSpeed:
        appendRow(out, index++,
                  {0, kMavFrameMission, kMavCmdDoChangeSpeed, 0.0, 0.0, 0.0, kSpeedTypeAirspeed,
                   step.airspeed_mps, -1.0});
        break;
      case MissionStep::Kind::Waypoint:
        appendRow(out, index++,
                  {0, kMavFrameGlobalRelativeAlt, kMavCmdNavWaypoint, step.geo.lat_deg, step.geo.lon_deg,
                   step.alt_rel_m});
        break;
      case MissionStep::Kind::Land:
        appendRow(out, index++,
                  {0, kMavFrameGlobalRelativeAlt, kMavCmdNavLand, step.geo.lat_deg, step.geo.lon_deg,
                   step.alt_rel_m});
        break;
      case MissionStep::Kind::ReturnToLaunch:
        appendRow(out, index++, {0, kMavFrameMission, kMavCmdNavReturnToLaunch, 0.0, 0.0, 0.0});
        break;
    }
  }
  return out;
}

}  // namespace pdm
