// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/waypoint_limits.h"

#include "io/scenario_reader.h"

namespace pdm {

AirspeedWindow waypointAirspeedWindow(const VehicleParams& vehicle, double altitude_amsl_m) {
  return {levelStallSpeed_mps(vehicle, altitude_amsl_m), 2.0 * vehicle.cruise_speed_mps};
}

}  // namespace pdm
