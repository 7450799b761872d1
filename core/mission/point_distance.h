// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Leg lengths of the kinematic vehicle (mission/kinematic_settings.h): the distance functions with TSPLIB's
// exact rounding (G. Reinelt, TSPLIB 95, section 2; GEO with the degrees truncated as TSPLIB's FAQ says) and
// the table of every leg of a scenario. Pure functions, thread-safe.
#include <string_view>
#include <vector>

#include "mission/kinematic_settings.h"
#include "sim/waypoint.h"

namespace pdm {

struct Scenario;

// "euclidean", "EUC_2D", "CEIL_2D", "ATT", "GEO" ("matrix" for DistanceKind::Matrix): planning.distance.
[[nodiscard]] std::string_view distanceKindName(DistanceKind kind);

// The length of the leg a -> b for a coordinate-based kind (not DistanceKind::Matrix).
[[nodiscard]] double pointDistance(DistanceKind kind, const Waypoint& a, const Waypoint& b);

// n x n leg lengths, row-major in the order of scenario.waypoints (the diagonal 0); the scenario must have
// kinematic settings (a Matrix of the right size is copied as it is).
[[nodiscard]] std::vector<double> legLengthTable(const Scenario& scenario);

}  // namespace pdm
