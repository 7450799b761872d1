// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/geodesy.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>

namespace pdm {
namespace {

// The anchor's height is taken as the ellipsoidal height of home: the geoid offset shifts every point of
// the mission alike and changes horizontal positions by far less than a millimetre.
GeographicLib::LocalCartesian cartesian(const GeoHome& home) {
  return GeographicLib::LocalCartesian(home.lat_deg, home.lon_deg, home.alt_amsl_m);
}

}  // namespace

LocalFrame::LocalFrame(const GeoHome& home)
    : home_(home), cartesian_(std::make_shared<const GeographicLib::LocalCartesian>(cartesian(home))) {}

GeodeticPoint LocalFrame::toGeodetic(double x_m, double y_m, double z_m) const {
  GeodeticPoint p;
  double h_ellipsoid = 0.0;
  cartesian_->Reverse(x_m, y_m, z_m, p.lat_deg, p.lon_deg, h_ellipsoid);
  p.alt_amsl_m = home_.alt_amsl_m + z_m;
  return p;
}

LocalPoint LocalFrame::toLocal(double lat_deg, double lon_deg, double alt_amsl_m) const {
  const GeographicLib::LocalCartesian& lc = *cartesian_;
  LocalPoint p;
  p.z_m = alt_amsl_m - home_.alt_amsl_m;
  // toGeodetic dropped the ellipsoidal height h that Reverse returned; find it again as the h whose ENU
  // point has the wanted z. dz/dh is the cosine of the angle between the two verticals (1 - 1e-5 at 20 km),
  // so this fixed-point iteration gains about five digits per step.
  double h = alt_amsl_m;
  double x = 0.0, y = 0.0, z = 0.0;
  for (int i = 0; i < 20; ++i) {
    lc.Forward(lat_deg, lon_deg, h, x, y, z);
    const double dz = p.z_m - z;
    if (std::abs(dz) < 1e-9) break;
    h += dz;
  }
  p.x_m = x;
  p.y_m = y;
  return p;
}

}  // namespace pdm
