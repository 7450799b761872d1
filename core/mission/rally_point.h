// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A rally point (docs/formats.md#geofences-and-rally-points-geofence-rally_points, docs/formats.md): an alternate landing site, in the local frame. A
// route may end at home or at one rally point; its id is distinct from every waypoint's. Plain value type.
#include <string>

namespace pdm {

struct RallyPoint {
  int id = 0;
  std::string name;
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  bool operator==(const RallyPoint&) const = default;
};

}  // namespace pdm
