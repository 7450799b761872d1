// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/mission_item_import.h"

#include <cmath>

#include "io/mav_command.h"
#include "io/number_text.h"
#include "io/waypoint_limits.h"

namespace pdm {
namespace {

bool isWaypointCommand(int command) {
  switch (command) {
    case kMavCmdNavWaypoint:
    case kMavCmdNavSplineWaypoint:
    case kMavCmdNavLoiterUnlimited:
    case kMavCmdNavLoiterTurns:
    case kMavCmdNavLoiterTime:
    case kMavCmdNavLoiterToAlt:
      return true;
    default:
      return false;
  }
}

std::string text(double v) {
  return shortestNumber(v);
}

}  // namespace

bool MissionItemImporter::setHome(double lat_deg, double lon_deg, double alt_amsl_m,
                                  const std::string& where) {
  if (!std::isfinite(lat_deg) || std::abs(lat_deg) > 90.0) {
    issues_->add(where, "home latitude must be in [-90, 90] (found " + text(lat_deg) + ")");
    return false;
  }
  if (!std::isfinite(lon_deg) || std::abs(lon_deg) > 180.0) {
    issues_->add(where, "home longitude must be in [-180, 180] (found " + text(lon_deg) + ")");
    return false;
  }
  if (!std::isfinite(alt_amsl_m)) {
    issues_->add(where, "home altitude must be a finite number");
    return false;
  }
  if (lat_deg == 0.0 && lon_deg == 0.0) {
    issues_->add(
        where, "home position is 0, 0 (not set); set the home position in the ground station and save again");
    return false;
  }
  home_ = GeoHome{lat_deg, lon_deg, alt_amsl_m};
  return true;
}

void MissionItemImporter::add(const MissionItemFields& item, const MissionItemSource& source) {
  const std::string& where = source.item;
  const std::string cmd = integerText(item.command);
  if (item.command == kMavCmdNavTakeoff)
    return note(where, "take-off (command 22) skipped: the aircraft is airborne");
  if (item.command == kMavCmdNavLand)
    return note(where, "land (command 21) skipped: every route ends at home");
  if (item.command == kMavCmdNavReturnToLaunch)
    return note(where, "return-to-launch (command 20) skipped: every route ends at home");
  if (!isWaypointCommand(item.command)) return note(where, "command " + cmd + " has no position; skipped");

  const bool amsl = item.frame == kMavFrameGlobal || item.frame == kMavFrameGlobalInt;
  const bool relative =
      item.frame == kMavFrameGlobalRelativeAlt || item.frame == kMavFrameGlobalRelativeAltInt;
  if (item.frame == kMavFrameGlobalTerrainAlt || item.frame == kMavFrameGlobalTerrainAltInt)
    return issue(where,
                 "frame " + integerText(item.frame) +
                     " (altitude above terrain) cannot be converted without terrain data; use relative (3) "
                     "or AMSL (0)");
  if (!amsl && !relative)
    return issue(where,
                 "frame " + integerText(item.frame) + " is not supported (expected 0 AMSL or 3 relative)");

  if (!std::isfinite(item.lat_deg) || std::abs(item.lat_deg) > 90.0)
    return issue(source.lat, "latitude must be in [-90, 90] (found " + text(item.lat_deg) + ")");
  if (!std::isfinite(item.lon_deg) || std::abs(item.lon_deg) > 180.0)
    return issue(source.lon, "longitude must be in [-180, 180] (found " + text(item.lon_deg) + ")");
  if (!std::isfinite(item.alt_m)) return issue(source.alt, "altitude must be a finite number");
  if (item.lat_deg == 0.0 && item.lon_deg == 0.0)
    return note(where, "waypoint at 0, 0 (ArduPilot: the current position) skipped");
  if (!home_) return;  // reported where the home was read

  const LocalFrame frame(*home_);
  const double alt_amsl_m = relative ? home_->alt_amsl_m + item.alt_m : item.alt_m;
  ImportedWaypoint w;
  w.position = frame.toLocal(item.lat_deg, item.lon_deg, alt_amsl_m);
  w.sequence = item.sequence;
  w.source = where;
  if (!(kWaypointXYRange_m.contains(w.position.x_m) && kWaypointXYRange_m.contains(w.position.y_m)))
    return issue(source.lat, "position is " +
                                 text(std::round(std::hypot(w.position.x_m, w.position.y_m) / 1000.0)) +
                                 " km from home; a scenario allows at most " +
                                 text(kWaypointXYRange_m.hi / 1000.0) + " km east-west and north-south");
  if (!kWaypointZRange_m.contains(w.position.z_m))
    return issue(source.alt,
                 "height above home " + text(w.position.z_m) + " m " + kWaypointZRange_m.describe());
  waypoints_.push_back(std::move(w));
}

RouteImportResult MissionItemImporter::finish() {
  RouteImportResult r;
  if (issues_->empty() && home_ && waypoints_.empty())
    issues_->add("", "the file holds no waypoint with a position to import");
  r.home = home_;
  r.waypoints = std::move(waypoints_);
  r.issues = issues_->take();
  r.notes = notes_.take();
  return r;
}

}  // namespace pdm
