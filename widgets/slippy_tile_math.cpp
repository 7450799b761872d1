// SPDX-License-Identifier: GPL-3.0-or-later
#include "slippy_tile_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pdm::gui {
namespace {

double radians(double deg) {
  return deg * std::numbers::pi / 180.0;
}

}  // namespace

TileCoordinate SlippyTileMath::coordinate(double lat_deg, double lon_deg, int z) {
  const double n = std::ldexp(1.0, z);
  const double lat = radians(std::clamp(lat_deg, -kMaxLatitudeDeg, kMaxLatitudeDeg));
  return {(lon_deg + 180.0) / 360.0 * n, (1.0 - std::asinh(std::tan(lat)) / std::numbers::pi) / 2.0 * n};
}

TileId SlippyTileMath::tileAt(double lat_deg, double lon_deg, int z) {
  const TileCoordinate c = coordinate(lat_deg, lon_deg, z);
  const int last = (1 << z) - 1;
  return {z, std::clamp(static_cast<int>(std::floor(c.x)), 0, last),
          std::clamp(static_cast<int>(std::floor(c.y)), 0, last)};
}

TileLatLon SlippyTileMath::latLonAt(double x, double y, int z) {
  const double n = std::ldexp(1.0, z);
  const double lat = std::atan(std::sinh(std::numbers::pi * (1.0 - 2.0 * y / n)));
  return {lat * 180.0 / std::numbers::pi, x / n * 360.0 - 180.0};
}

double SlippyTileMath::metresPerPixel(double lat_deg, int z) {
  return std::cos(radians(lat_deg)) * 2.0 * std::numbers::pi * kEarthRadius_m /
         (kTilePixels * std::ldexp(1.0, z));
}

int SlippyTileMath::bestZoom(double screen_metres_per_pixel, double lat_deg,
                             const std::vector<int>& available) {
  int best = -1;
  double best_error = 0.0;
  for (int z : available) {
    // Ratios, not differences: one zoom level is a factor of two at every scale.
    const double error = std::abs(std::log2(metresPerPixel(lat_deg, z) / screen_metres_per_pixel));
    if (best < 0 || error < best_error) {
      best = z;
      best_error = error;
    }
  }
  return best;
}

}  // namespace pdm::gui
