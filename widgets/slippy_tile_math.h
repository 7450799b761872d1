// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The maths of slippy-map tiles ({z}/{x}/{y}.png, the OpenStreetMap / spherical Web Mercator layout,
// EPSG:3857): tile x grows east from longitude -180, tile y grows south from latitude +85.0511 (the Mercator
// square), 2^z tiles per side of 256 pixels. Pure functions of degrees and tile numbers; no Qt, thread-safe.
#include <vector>

namespace pdm::gui {

struct TileId {
  int z = 0;
  int x = 0;
  int y = 0;
  bool operator==(const TileId&) const = default;
};

struct TileLatLon {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

// Fractional tile coordinates: the integer parts are the tile, the fractions the position inside it.
struct TileCoordinate {
  double x = 0.0;
  double y = 0.0;
};

class SlippyTileMath {
 public:
  static constexpr int kTilePixels = 256;
  static constexpr double kMaxLatitudeDeg = 85.05112877980659;  // atan(sinh(pi)): the square's edge
  static constexpr double kEarthRadius_m = 6378137.0;           // of the Web Mercator sphere

  // Latitude clamped to the Mercator square.
  [[nodiscard]] static TileCoordinate coordinate(double lat_deg, double lon_deg, int z);
  // The tile holding a point, clamped to 0 .. 2^z - 1.
  [[nodiscard]] static TileId tileAt(double lat_deg, double lon_deg, int z);
  // The position of fractional tile coordinates: (x, y) is the tile's north-west corner, (x + 1, y + 1) its
  // south-east corner, (x + 0.5, y + 0.5) its centre.
  [[nodiscard]] static TileLatLon latLonAt(double x, double y, int z);
  // Ground metres per tile pixel at a latitude (Mercator stretches by 1 / cos(lat)).
  [[nodiscard]] static double metresPerPixel(double lat_deg, int z);
  // The zoom among `available` whose tile pixel is closest (by ratio) to `screen_metres_per_pixel`; -1 when
  // `available` is empty. Past the coarsest or finest level, that level (tiles are then stretched or shrunk).
  [[nodiscard]] static int bestZoom(double screen_metres_per_pixel, double lat_deg,
                                    const std::vector<int>& available);
};

}  // namespace pdm::gui
