// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Closed-form kinematics of a flight segment (paper eqs 7-14): within a segment acceleration, bank and
// flight-path angle are constant, so position, heading and airspeed are exact functions of time — a level
// speed change, a straight climb or descent, or a balanced climbing turn (a helix, dz/dt = v sin(gamma)).
// Pure functions; the integrator only carries the battery and temperature states.
#include "sim/flight_segment.h"

namespace pdm {

struct Kinematics {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double heading_rad = 0.0;   // math convention, from east counter-clockwise
  double airspeed_mps = 0.0;
};

// The kinematic state `t_s` seconds after the start of `segment`, which began at `start`.
[[nodiscard]] Kinematics kinematicsAfter(const FlightSegment& segment, const Kinematics& start, double t_s);

}  // namespace pdm
