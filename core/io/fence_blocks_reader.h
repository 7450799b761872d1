// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reads the scenario keys of docs/formats.md#geofences-and-rally-points-geofence-rally_points (docs/formats.md "Geofences and rally points"):
// `geofence` (margin, inclusion and exclusion polygons and circles) and `rally_points`, reporting each
// problem under its JSON pointer: fewer than 3 points, a polygon whose edges cross, a radius <= 0, home
// outside an inclusion zone or inside an exclusion zone, a rally id that a waypoint or another rally point
// already has. Part of the scenario reader; stateless, thread-safe.
#include <set>

#include "io/json_object_reader.h"
#include "mission/scenario.h"

namespace pdm {

void readGeofence(JsonObjectReader& root, Scenario& s);
// `waypoint_ids`: the ids the waypoints already use.
void readRallyPoints(JsonObjectReader& root, const std::set<int>& waypoint_ids, Scenario& s);

}  // namespace pdm
