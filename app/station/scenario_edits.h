// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The scenario edits whose consequences reach beyond one value, as pure functions: a new waypoint joins the
// initial route before the final return home; removing one takes it out of the route and moves a fault onset
// on a leg through it to the leg that replaces it. The undo commands and the edit checks share them. Qt-free.
#include <vector>

#include "mission/scenario.h"

namespace pdm::station {

// A waypoint at (x, y) with the next free id, the altitude of the last waypoint added, the vehicle's
// default airspeed and bank, and a reward of 50.
[[nodiscard]] Waypoint newWaypointAt(const Scenario& scenario, double x_m, double y_m);
// The initial route with `id` flown last before the final return home.
[[nodiscard]] std::vector<int> routeWithWaypoint(const std::vector<int>& route, int id);
// The scenario with `w` appended to the waypoints and joining the route (routeWithWaypoint).
[[nodiscard]] Scenario withWaypoint(const Scenario& scenario, const Waypoint& w);
// The scenario without waypoint `id`: route and fault onsets adjusted.
[[nodiscard]] Scenario withoutWaypoint(const Scenario& scenario, int id);

}  // namespace pdm::station
