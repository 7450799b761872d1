// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The rules that .plan and .waypoints import share once an item's fields are read: which commands are
// waypoints (loiters become waypoints at their position, with a note), which frames can be converted (an
// altitude above terrain is taken above home, with a note, unless strict: there is no terrain data), the
// airspeed a DO_CHANGE_SPEED sets for the waypoints after it, the home check, and the position ranges of a
// scenario (docs/formats.md). Collects into a caller-owned IssueList; not thread-safe.
#include <optional>
#include <string>

#include "io/geodesy.h"
#include "io/load_issue.h"
#include "io/route_import.h"

namespace pdm {

// Where each part of an item was found, for messages: all "line 4" in a .waypoints file; in a .plan the item
// "/mission/items/2" and its params "/mission/items/2/params/4" (lat), ".../5" (lon), ".../6" (alt).
struct MissionItemSource {
  std::string item, lat, lon, alt;
};

struct MissionItemFields {
  int sequence = 0;
  int command = 0;
  int frame = 0;
  double param1 = 0.0, param2 = 0.0;                 // DO_CHANGE_SPEED: speed type, speed (m/s)
  double lat_deg = 0.0, lon_deg = 0.0, alt_m = 0.0;  // alt NaN when the file has none (a .plan's null)
  // QGroundControl's own altitude keys (.plan only): `Altitude`, `AltitudeMode` (1 relative, 2 AMSL,
  // 3 calculated above terrain, 4 terrain frame) and whether `AMSLAltAboveTerrain` holds a number.
  std::optional<double> altitude;
  std::optional<int> altitude_mode;
  std::optional<double> amsl_alt_above_terrain;
};

class MissionItemImporter {
 public:
  // Problems go to `issues`, which must outlive the importer (a reader adds its own parse problems there
  // too). `strict`: items that need terrain data are issues instead of notes.
  explicit MissionItemImporter(IssueList& issues, bool strict = false) : issues_(&issues), strict_(strict) {}

  // Checks the home position (latitude, longitude range, not the unset 0, 0); false when it is unusable.
  bool setHome(double lat_deg, double lon_deg, double alt_amsl_m, const std::string& where);
  // A waypoint, a note (skipped on purpose) or an issue.
  void add(const MissionItemFields& item, const MissionItemSource& where);
  void issue(const std::string& where, std::string message) { issues_->add(where, std::move(message)); }
  void note(const std::string& where, std::string message) { notes_.add(where, std::move(message)); }
  [[nodiscard]] bool hasIssues() const { return !issues_->empty(); }
  [[nodiscard]] const std::optional<GeoHome>& home() const { return home_; }
  // Moves everything into a result; "no waypoint" is an issue when the file held none.
  RouteImportResult finish();

 private:
  // The altitude above home of a positioned item, or nothing (reported).
  std::optional<double> heightAboveHome(const MissionItemFields& item, const MissionItemSource& source);
  void changeSpeed(const MissionItemFields& item, const std::string& where);

  std::optional<GeoHome> home_;
  std::vector<ImportedWaypoint> waypoints_;
  IssueList* issues_;
  bool strict_ = false;
  IssueList notes_;
  std::optional<double> airspeed_mps_;  // set by the last DO_CHANGE_SPEED
  std::string airspeed_source_;
};

}  // namespace pdm
