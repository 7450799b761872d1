// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What a route's id means to the simulator (docs/formats.md#geofences-and-rally-points-geofence-rally_points, docs/formats.md): a waypoint of the
// scenario, or one of its rally points as a landing target. A rally point is flown to under home's
// constraints (its airspeed and bank: the approach of a landing), and landing there forfeits home's reward,
// which the flight has counted since take-off: the target's reward is minus home's. Pure functions.
#include <optional>

#include "mission/scenario.h"

namespace pdm {

[[nodiscard]] Waypoint rallyTarget(const Scenario& scenario, const RallyPoint& rally);
// The waypoint, or the rally point as a landing target, with this id; nothing when neither exists.
[[nodiscard]] std::optional<Waypoint> routeTarget(const Scenario& scenario, int id);

}  // namespace pdm
