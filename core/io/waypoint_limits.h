// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The values a waypoint may take (docs/formats.md#scenario-files-pdm-scenario-version-1), in one place for everything that checks them: the
// scenario loader, which reports a breach under its JSON path, the mission import, and the station's
// waypoint table, which refuses such an edit. Beside the hard limits, the plausibility warnings: values the
// loader accepts but the vehicle cannot fly as planned (docs/formats.md "Plausibility warnings"), which
// `pdm validate` prints and the table marks, never refuses. Lengths in metres of the local frame (z above
// home), airspeed in m/s, bank in degrees. Constants and pure functions; thread-safe.
#include <string>
#include <vector>

#include "io/value_range.h"
#include "model/vehicle_params.h"
#include "sim/waypoint.h"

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

// A waypoint value inside the limits that the vehicle still cannot fly as planned.
struct WaypointWarning {
  enum class Kind {
    TurnStall,    // in the banked turn toward it the wing needs C_L above C_L,max at that air density
    ClimbEnergy,  // climbing from home to its height alone needs more energy than the full pack stores
  };
  Kind kind = Kind::TurnStall;
  std::string key;      // the waypoint's JSON key the warning is about: "airspeed_mps" or "z_m"
  std::string message;  // one line, SI units, e.g. "the climb to 15000 m above home ..."
};

// The plausibility warnings of `w` for `vehicle` with home at home_alt_amsl_m (air from the core's ISA
// atmosphere, the pack's energy from its battery model); empty when none applies. Values outside the hard
// limits above give no warning here (the loader reports them as errors).
[[nodiscard]] std::vector<WaypointWarning> waypointWarnings(const VehicleParams& vehicle,
                                                            double home_alt_amsl_m, const Waypoint& w);

}  // namespace pdm
