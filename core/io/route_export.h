// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Export of the route the aircraft flies next (docs/formats.md#route-files-in-the-station-file-menu) to QGroundControl .plan, QGC WPL 110
// .waypoints, KML, GeoJSON and CSV. RouteExport holds everything a writer needs, by value; each writer is a
// pure function of it (one file per format) returning the file's text, with '.' decimal points whatever the
// locale. Positions go through LocalFrame (io/geodesy.h). Stateless functions, thread-safe.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/geodesy.h"
#include "mission/route_prediction.h"
#include "mission/scenario.h"

namespace pdm {

enum class RouteFormat { QgcPlan, Waypoints, Kml, GeoJson, Csv };

// MAV_AUTOPILOT values as QGroundControl writes them in `firmwareType`.
enum class Firmware { ArduPilot = 3, Px4 = 12 };

struct RouteExportOptions {
  RouteFormat format = RouteFormat::QgcPlan;
  bool land = false;  // end with a land item at home instead of return-to-launch
  Firmware firmware = Firmware::ArduPilot;
  double cruise_speed_mps = 0.0;  // .plan `cruiseSpeed`; <= 0: the vehicle's cruise speed v_c
  std::string ground_station = "PDM Station";
};

struct RouteExport {
  Scenario scenario;
  std::vector<int> route;  // ids still to fly after the fault, ending at home (1) or a rally id
  std::vector<WaypointArrival> arrivals;  // empty, or one per entry of route (the CSV's predictions)
  // Empty, or one list per entry of route: the detour points the leg into that entry flies through to keep
  // the geofence (FlownLeg::detour), written as waypoint items before it.
  std::vector<std::vector<LocalPoint>> detours;
  RouteExportOptions options;
};

// Columns of the route CSV; the last three are the predictions at arrival (empty when not predicted).
inline constexpr std::string_view kRouteCsvHeader =
    "id,name,x_m,y_m,z_m,lat_deg,lon_deg,alt_rel_m,airspeed_mps,reward,arrival_t_s,soc,motor_temp_c";

// One entry of the route with its position in both frames.
struct RoutePoint {
  Waypoint waypoint;  // the scenario's, or a rally point as its landing target (mission/route_target.h)
  GeodeticPoint geo;
  const WaypointArrival* arrival = nullptr;  // nullptr when no prediction was given
  bool rally = false;                        // a rally point (the route's last entry)
  bool detour = false;                       // a detour point (trackPoints only; waypoint.id 0)
};

// What the .plan and .waypoints writers put in the mission, in order (docs/formats.md#route-files-in-the-station-file-menu): a
// DO_CHANGE_SPEED before the first waypoint and wherever the next leg's airspeed changes, the detour points
// and the waypoints of the route, then return-to-launch, a land item at home (--land) or a land item at the
// rally point the route ends at.
struct MissionStep {
  enum class Kind { ChangeSpeed, Waypoint, ReturnToLaunch, Land };
  Kind kind = Kind::Waypoint;
  double airspeed_mps = 0.0;  // ChangeSpeed
  GeodeticPoint geo;          // Waypoint, Land
  double alt_rel_m = 0.0;     // Waypoint, Land: height above home
};

// "plan", "waypoints", "kml", "geojson", "csv".
[[nodiscard]] std::string_view routeFormatName(RouteFormat format);
[[nodiscard]] std::optional<RouteFormat> routeFormatFromName(std::string_view name);
// "ardupilot", "px4" (the command line's --firmware and the station's setting).
[[nodiscard]] std::string_view firmwareName(Firmware firmware);
[[nodiscard]] std::optional<Firmware> firmwareFromName(std::string_view name);
// By the file's extension, case-insensitive (.plan, .waypoints, .kml, .geojson or .json, .csv).
[[nodiscard]] std::optional<RouteFormat> formatFromPath(const std::filesystem::path& path);

// Why the export cannot be written (empty route, not ending at home, unknown id, arrivals of another
// length), or nothing.
[[nodiscard]] std::optional<std::string> routeExportProblem(const RouteExport& e);
// Every entry of the route, final home included. Requires routeExportProblem(e) to be empty.
[[nodiscard]] std::vector<RoutePoint> routePoints(const RouteExport& e);
// The route's entries with the detour points before each (the line the aircraft flies, for KML and GeoJSON).
[[nodiscard]] std::vector<RoutePoint> trackPoints(const RouteExport& e);
// How the route ends: "return_to_launch", "land" (at home) or "land_at_rally".
[[nodiscard]] std::string_view routeEndName(const RouteExport& e);
// The mission the ground-station formats carry. Requires routeExportProblem(e) to be empty.
[[nodiscard]] std::vector<MissionStep> missionSteps(const RouteExport& e);

// The writers; each requires routeExportProblem(e) to be empty.
[[nodiscard]] std::string writeQgcPlan(const RouteExport& e);
[[nodiscard]] std::string writeWaypointsFile(const RouteExport& e);
[[nodiscard]] std::string writeKml(const RouteExport& e);
[[nodiscard]] std::string writeGeoJson(const RouteExport& e);
[[nodiscard]] std::string writeRouteCsv(const RouteExport& e);
// The writer of e.options.format.
[[nodiscard]] std::string writeRouteText(const RouteExport& e);

// Checks, writes a temporary file beside `path` and renames it over `path` (never a half-written file).
// On failure returns false with the reason in *error (when not null).
bool saveRouteFile(const RouteExport& e, const std::filesystem::path& path, std::string* error);

}  // namespace pdm
