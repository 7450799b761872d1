// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What a plan adds to the map about geofences and rally points (docs/station.md, "Geofences and rally
// points"): the detour points of every ranked candidate that flies around a zone (its straight legs on the
// map then bend around the zone too) and, for the chosen route, where a direct flight to each rally point is
// last predicted to land ("Field B until 5:40"); and the same as one line for the candidate list's tooltip
// ("no return home, but Field B reachable until 5:40"). Pure functions; GUI thread (Qt value types).
#include <QString>
#include <vector>

#include "map_scene.h"
#include "route_prediction.h"

namespace pdm::station {

// `predictions[i]` is the prediction of `routes[i]`; `chosen` the index of the chosen one (-1: none).
void addFenceDetails(gui::MapScene& scene, const std::vector<std::vector<int>>& routes,
                     const std::vector<RoutePrediction>& predictions, int chosen);
// The rally points' points of no return of a prediction, in words; "" without rally points.
[[nodiscard]] QString rallyNoReturnNote(const RoutePrediction& p);
// m:ss of a mission time.
[[nodiscard]] QString missionClock(double t_s);

}  // namespace pdm::station
