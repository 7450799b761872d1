// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Turns a route prediction into the map's predicted ground track: the trajectory's x, y samples from the
// replanning moment on (the flight before it is the map's flown track), the route's colour, its point of
// no return. Pure; GUI thread (Qt value types).
#include "map_track.h"
#include "route_prediction.h"

namespace pdm::station {

[[nodiscard]] gui::MapTrack predictedTrack(const RoutePrediction& prediction, double from_t_s,
                                           const QColor& color, bool chosen);

}  // namespace pdm::station
