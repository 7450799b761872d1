// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What `pdm validate` and the station warn about (exit 0) in a scenario with a geofence or rally points
// (docs/formats.md, "Geofences and rally points"): a waypoint or rally point outside an inclusion zone or
// inside an exclusion zone (by the margin), and the initial route's flight before the fault crossing a zone
// (it is flown as planned: the fence holds from the replanning point on). Each names the JSON path of what
// it is about and the zone's. Pure functions; each call flies the initial route with its own simulator.
#include <string>
#include <vector>

#include "mission/scenario.h"

namespace pdm {

struct FenceWarning {
  std::string path;  // JSON pointer of the waypoint, rally point or the initial route
  std::string message;
};

[[nodiscard]] std::vector<FenceWarning> fenceWarnings(const Scenario& scenario);

}  // namespace pdm
