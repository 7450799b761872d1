// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The local frame of a scenario (docs/formats.md#route-files-in-the-station-file-menu): x east, y north, z up in metres, anchored at the
// scenario's home, to and from WGS84. Horizontal positions follow GeographicLib::LocalCartesian; heights stay
// "flat" (alt AMSL = home AMSL + z), as ground stations read relative altitudes. The only user of
// GeographicLib. A small value type; const methods, safe to share between threads.
#include <memory>

#include "mission/scenario.h"

namespace GeographicLib {
class LocalCartesian;
}

namespace pdm {

struct GeodeticPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_amsl_m = 0.0;  // home AMSL + z (not the ellipsoidal height of the ENU point)
};

struct LocalPoint {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
};

class LocalFrame {
 public:
  // home.lat_deg must be in [-90, 90] (the scenario loader checks it).
  explicit LocalFrame(const GeoHome& home);

  [[nodiscard]] const GeoHome& home() const { return home_; }

  // lat/lon from LocalCartesian(home).Reverse(x, y, z) with the point's own z; alt = home AMSL + z.
  [[nodiscard]] GeodeticPoint toGeodetic(double x_m, double y_m, double z_m) const;
  // The inverse of toGeodetic: z = alt - home AMSL, and x, y such that toGeodetic gives lat/lon back
  // (exact to rounding for points within 1000 km of home).
  [[nodiscard]] LocalPoint toLocal(double lat_deg, double lon_deg, double alt_amsl_m) const;

 private:
  GeoHome home_;
  // Built once per frame (its rotation costs trigonometry), shared by copies; const use is thread-safe.
  std::shared_ptr<const GeographicLib::LocalCartesian> cartesian_;
};

}  // namespace pdm
