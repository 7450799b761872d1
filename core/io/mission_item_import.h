// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The rules that .plan and .waypoints import share once an item's fields are read: which commands are
// waypoints, which frames can be converted, the home check, and the position ranges of a scenario
// (FORMATS.md section 1). Collects into a caller-owned IssueList; not thread-safe.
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
  double lat_deg = 0.0, lon_deg = 0.0, alt_m = 0.0;
};

class MissionItemImporter {
 public:
  // Problems go to `issues`, which must outlive the importer (a reader adds its own parse problems there
  // too).
  explicit MissionItemImporter(IssueList& issues) : issues_(&issues) {}

  // Checks the home position (latitude, longitude range, not the unset 0, 0); false when it is unusable.
  bool setHome(double lat_deg, double lon_deg, double alt_amsl_m, const std::string& where);
  // A waypoint, a note (skipped on purpose) or an issue.
  void add(const MissionItemFields& item, const MissionItemSource& where);
  void issue(const std::string& where, std::string message) { issues_->add(where, std::move(message)); }
  void note(const std::string& where, std::string message) { notes_.add(where, std::move(message)); }
  [[nodiscard]] bool hasIssues() const { return !issues_->empty(); }
  // Moves everything into a result; "no waypoint" is an issue when the file held none.
  RouteImportResult finish();

 private:
  std::optional<GeoHome> home_;
  std::vector<ImportedWaypoint> waypoints_;
  IssueList* issues_;
  IssueList notes_;
};

}  // namespace pdm
