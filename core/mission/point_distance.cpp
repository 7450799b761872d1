// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/point_distance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mission/scenario.h"
#include "pdm/error.h"

namespace pdm {
namespace {

// TSPLIB's nint: the nearest integer, halves rounded up (for the non-negative lengths it is applied to).
double nint(double x) {
  return std::floor(x + 0.5);
}

// TSPLIB GEO: DDD.MM (degrees and minutes) to radians with TSPLIB's own value of pi.
double geoRadians(double x) {
  constexpr double kPi = 3.141592;
  const double deg = std::trunc(x);
  const double min = x - deg;
  return kPi * (deg + 5.0 * min / 3.0) / 180.0;
}

}  // namespace

std::string_view distanceKindName(DistanceKind kind) {
  switch (kind) {
    case DistanceKind::Euclidean:
      return "euclidean";
    case DistanceKind::Euc2d:
      return "EUC_2D";
    case DistanceKind::Ceil2d:
      return "CEIL_2D";
    case DistanceKind::Att:
      return "ATT";
    case DistanceKind::Geo:
      return "GEO";
    case DistanceKind::Matrix:
      return "matrix";
  }
  return "euclidean";
}

double pointDistance(DistanceKind kind, const Waypoint& a, const Waypoint& b) {
  const double dx = a.x_m - b.x_m, dy = a.y_m - b.y_m;
  switch (kind) {
    case DistanceKind::Euclidean:
      return std::hypot(dx, dy, a.z_m - b.z_m);
    case DistanceKind::Euc2d:
      return nint(std::sqrt(dx * dx + dy * dy));
    case DistanceKind::Ceil2d:
      return std::ceil(std::sqrt(dx * dx + dy * dy));
    case DistanceKind::Att: {
      const double r = std::sqrt((dx * dx + dy * dy) / 10.0);
      const double t = nint(r);
      return t < r ? t + 1.0 : t;
    }
    case DistanceKind::Geo: {
      constexpr double kEarthRadius_km = 6378.388;
      const double lat_a = geoRadians(a.x_m), lon_a = geoRadians(a.y_m);
      const double lat_b = geoRadians(b.x_m), lon_b = geoRadians(b.y_m);
      const double q1 = std::cos(lon_a - lon_b), q2 = std::cos(lat_a - lat_b), q3 = std::cos(lat_a + lat_b);
      // acos's argument can leave [-1, 1] by rounding for (nearly) coincident points.
      const double c = std::clamp(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3), -1.0, 1.0);
      return std::trunc(kEarthRadius_km * std::acos(c) + 1.0);
    }
    case DistanceKind::Matrix:
      break;
  }
  throw ConfigurationError("pointDistance: an explicit matrix has no distance function", "distance");
}

std::vector<double> legLengthTable(const Scenario& scenario) {
  if (!scenario.kinematic) throw ConfigurationError("legLengthTable: the scenario is not kinematic", "/vehicle");
  const KinematicSettings& k = *scenario.kinematic;
  const std::size_t n = scenario.waypoints.size();
  if (k.distance == DistanceKind::Matrix) {
    if (k.matrix.size() != n * n) throw ConfigurationError("legLengthTable: the matrix is not n x n", "/planning/distance/matrix");
    std::vector<double> table = k.matrix;
    for (std::size_t i = 0; i < n; ++i) table[i * n + i] = 0.0;
    return table;
  }
  std::vector<double> table(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j) table[i * n + j] = pointDistance(k.distance, scenario.waypoints[i], scenario.waypoints[j]);
  return table;
}

}  // namespace pdm
