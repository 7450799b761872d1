// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Writes the scenario keys of docs/formats.md#geofences-and-rally-points-geofence-rally_points (`geofence`, `rally_points`) in the key order of the
// format. Part of the scenario writer; pure functions.
#include <nlohmann/json.hpp>

#include "mission/scenario.h"

namespace pdm {

[[nodiscard]] nlohmann::ordered_json geofenceJson(const Geofence& fence);
[[nodiscard]] nlohmann::ordered_json rallyPointsJson(const std::vector<RallyPoint>& points);

}  // namespace pdm
