// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The values a waypoint may take (FORMATS.md section 1), in one place for everything that checks them: the
// scenario loader, which reports a breach under its JSON path, the mission import, and the station's
// waypoint table, which refuses such an edit. Lengths in metres of the local frame (z above home), airspeed
// in m/s, bank in degrees. Constants and one pure function; thread-safe.
#include "io/value_range.h"
#include "model/vehicle_params.h"

namespace pdm {

inline constexpr ValueRange kWaypointXYRange_m = ValueRange::closed(-1e6, 1e6);  // x_m and y_m each
inline constexpr ValueRange kWaypointZRange_m = ValueRange::closed(-500.0, 20000.0);
inline constexpr ValueRange kWaypointRewardRange = ValueRange::nonNegative();
inline constexpr ValueRange kWaypointAirspeedRange_mps = ValueRange::positive();  // without a vehicle
inline constexpr ValueRange kWaypointBankRange_deg = ValueRange::openClosed(0.0, 60.0);

// The airspeeds a vehicle may be commanded at a waypoint at altitude_amsl_m: above its level-flight stall
// speed there and below twice its cruise speed, both ends excluded.
struct AirspeedWindow {
  double stall_mps = 0.0;
  double max_mps = 0.0;
  [[nodiscard]] bool aboveStall(double airspeed_mps) const { return airspeed_mps > stall_mps; }
  [[nodiscard]] bool belowMax(double airspeed_mps) const { return airspeed_mps < max_mps; }
};

[[nodiscard]] AirspeedWindow waypointAirspeedWindow(const VehicleParams& vehicle, double altitude_amsl_m);

}  // namespace pdm
