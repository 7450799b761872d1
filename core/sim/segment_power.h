// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Thrust and electrical power of one flight segment at an airspeed: drag plus the weight's component along
// the path plus the segment's acceleration (eqs 4-8), and eq 17 through the drive. One definition for the
// simulator's right-hand side and the exact planner's bounds, so that a bound never drifts from what the
// simulator flies.
#include "model/propulsion.h"
#include "model/vehicle_model.h"
#include "sim/flight_segment.h"

namespace pdm {

[[nodiscard]] double segmentThrust(const VehicleModel& model, const FlightSegment& segment,
                                   double airspeed_mps);
[[nodiscard]] double segmentPower(const VehicleModel& model, const FlightSegment& segment,
                                  double airspeed_mps, const DriveConfig& drive);

}  // namespace pdm
