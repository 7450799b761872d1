// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The kinematic vehicle of a scenario (docs/formats.md#the-kinematic-vehicle-and-the-orienteering-literatures-files): a point that flies straight
// legs, a route's cost its length under `planning.distance`, the budget `planning.budget` a limit on that
// length, and `planning.end_id` the waypoint every route ends at (the start is home, id 1). The lowest rung
// of the model ladder (docs/planning.md). Plain data.
#include <vector>

namespace pdm {

// How a leg's length is measured. Euclidean is the 3-D length in the waypoints' own unit; the others are
// TSPLIB's 2-D functions with their rounding (EUC_2D nearest integer, CEIL_2D rounded up, ATT
// pseudo-Euclidean, GEO great-circle km on DDD.MM coordinates, x the latitude); Matrix an explicit table.
enum class DistanceKind { Euclidean, Euc2d, Ceil2d, Att, Geo, Matrix };

struct KinematicSettings {
  DistanceKind distance = DistanceKind::Euclidean;
  // DistanceKind::Matrix: n x n lengths, row-major, rows and columns in the order of Scenario::waypoints.
  std::vector<double> matrix;
  double budget = 0.0;  // the length a route may fly, in the distance's unit
  int end_id = 1;       // where every route ends
  bool operator==(const KinematicSettings&) const = default;
};

}  // namespace pdm
