// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/mission_item_import.h"

#include <cmath>

#include "io/mav_command.h"
#include "io/number_text.h"
#include "io/waypoint_limits.h"

namespace pdm {
namespace {

bool isLoiterCommand(int command) {
  return command == kMavCmdNavLoiterUnlimited || command == kMavCmdNavLoiterTurns ||
         command == kMavCmdNavLoiterTime || command == kMavCmdNavLoiterToAlt;
}

bool isWaypointCommand(int command) {
  return command == kMavCmdNavWaypoint || command == kMavCmdNavSplineWaypoint || isLoiterCommand(command);
}

bool isTerrainFrame(int frame) {
  return frame == kMavFrameGlobalTerrainAlt || frame == kMavFrameGlobalTerrainAltInt;
}

// QGroundControl's AltitudeMode values (QGroundControlQmlGlobal::AltitudeMode).
constexpr int kAltitudeModeRelative = 1;
constexpr int kAltitudeModeAbsolute = 2;
constexpr int kAltitudeModeCalcAboveTerrain = 3;
constexpr int kAltitudeModeTerrainFrame = 4;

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

void MissionItemImporter::changeSpeed(const MissionItemFields& item, const std::string& where) {
  const int type = static_cast<int>(item.param1);
  if (!(std::isfinite(item.param2) && item.param2 > 0.0))
    return note(where, "DO_CHANGE_SPEED without a speed (" + text(item.param2) + "): the speed is unchanged");
  if (type != kSpeedTypeAirspeed && type != kSpeedTypeGroundSpeed)
    return note(where,
                "DO_CHANGE_SPEED of speed type " + text(item.param1) +
                    " (climb or descent) skipped: only airspeed and ground speed set a waypoint's airspeed");
  if (type == kSpeedTypeGroundSpeed)
    note(where, "DO_CHANGE_SPEED sets a ground speed of " + text(item.param2) +
                    " m/s: taken as the airspeed of the waypoints after it (calm air)");
  airspeed_mps_ = item.param2;
  airspeed_source_ = where;
}

std::optional<double> MissionItemImporter::heightAboveHome(const MissionItemFields& item,
                                                           const MissionItemSource& source) {
  const std::string& where = source.item;
  enum class Ref { Amsl, Relative, Terrain };
  Ref ref = Ref::Relative;
  double alt = item.alt_m;
  const bool amsl = item.frame == kMavFrameGlobal || item.frame == kMavFrameGlobalInt;
  const bool relative =
      item.frame == kMavFrameGlobalRelativeAlt || item.frame == kMavFrameGlobalRelativeAltInt;
  if (!amsl && !relative && !isTerrainFrame(item.frame)) {
    issue(where, "frame " + integerText(item.frame) +
                     " is not supported (expected 0 AMSL, 3 relative or 10 terrain)");
    return std::nullopt;
  }
  ref = amsl ? Ref::Amsl : relative ? Ref::Relative : Ref::Terrain;
  if (!std::isfinite(alt) && item.altitude) {
    // QGroundControl keeps the altitude it shows in `Altitude` and may leave params[6] null.
    alt = *item.altitude;
    const int mode = item.altitude_mode.value_or(kAltitudeModeRelative);
    if (mode == kAltitudeModeAbsolute)
      ref = Ref::Amsl;
    else if (mode == kAltitudeModeRelative)
      ref = Ref::Relative;
    else if (mode == kAltitudeModeCalcAboveTerrain && item.amsl_alt_above_terrain)
      alt = *item.amsl_alt_above_terrain, ref = Ref::Amsl;
    else if (mode == kAltitudeModeCalcAboveTerrain || mode == kAltitudeModeTerrainFrame)
      ref = Ref::Terrain;
  }
  if (!std::isfinite(alt)) {
    issue(source.alt, "altitude must be a finite number");
    return std::nullopt;
  }
  if (ref == Ref::Terrain) {
    const std::string what = isTerrainFrame(item.frame)
                                 ? "frame " + integerText(item.frame) + " (above terrain)"
                                 : "AltitudeMode " + integerText(*item.altitude_mode) + " (above terrain)";
    if (strict_) {
      issue(where,
            what + " cannot be converted without terrain data (--strict); use relative (3) or AMSL (0)");
      return std::nullopt;
    }
    note(where, what + ": the altitude " + text(alt) + " m is taken above home (no terrain data)");
    return alt;
  }
  return ref == Ref::Amsl ? alt - (home_ ? home_->alt_amsl_m : 0.0) : alt;
}

void MissionItemImporter::add(const MissionItemFields& item, const MissionItemSource& source) {
  const std::string& where = source.item;
  const std::string cmd = integerText(item.command);
  if (item.command == kMavCmdNavTakeoff)
    return note(where, "take-off (command 22) skipped: the aircraft is airborne");
  if (item.command == kMavCmdNavLand)
    return note(where, "land (command 21) skipped: every route ends at home or a rally point");
  if (item.command == kMavCmdNavReturnToLaunch)
    return note(where, "return-to-launch (command 20) skipped: every route ends at home or a rally point");
  if (item.command == kMavCmdDoChangeSpeed) return changeSpeed(item, where);
  if (!isWaypointCommand(item.command)) return note(where, "command " + cmd + " has no position; skipped");

  const std::optional<double> height = heightAboveHome(item, source);
  if (!height) return;
  if (!std::isfinite(item.lat_deg) || std::abs(item.lat_deg) > 90.0)
    return issue(source.lat, "latitude must be in [-90, 90] (found " + text(item.lat_deg) + ")");
  if (!std::isfinite(item.lon_deg) || std::abs(item.lon_deg) > 180.0)
    return issue(source.lon, "longitude must be in [-180, 180] (found " + text(item.lon_deg) + ")");
  if (item.lat_deg == 0.0 && item.lon_deg == 0.0)
    return note(where, "waypoint at 0, 0 (ArduPilot: the current position) skipped");
  if (!home_) return;  // reported where the home was read
  if (isLoiterCommand(item.command))
    note(where,
         "loiter (command " + cmd + ") imported as a waypoint at its position: the route flies through it");

  const LocalFrame frame(*home_);
  ImportedWaypoint w;
  w.position = frame.toLocal(item.lat_deg, item.lon_deg, home_->alt_amsl_m + *height);
  w.sequence = item.sequence;
  w.source = where;
  w.airspeed_mps = airspeed_mps_;
  w.airspeed_source = airspeed_source_;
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
