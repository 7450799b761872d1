// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The turn of a leg in a steady wind (docs/uncertainty.md section 1): the aircraft banks at constant airspeed, so
// in the ground frame its circle drifts with the wind, and it rolls out when its ground velocity (air
// velocity plus wind) points at the target; the straight that follows is then flown crabbed along a fixed
// ground track. In calm air this is the tangent construction of LegPlanner. Pure functions.
// Two solvers find the same roll-out (docs/simulator.md#numerics): the reference scans the circle in
// 15-degree brackets evaluating the full aim at each and closes the bracket by regula falsi; the default
// scans the brackets by the sign of the cross product alone (sines by angle addition, certified against
// rounding, else evaluated exactly) and closes the bracket by safeguarded Newton on that product, to
// within 1e-12 rad of the reference at a fraction of its cost.
#include "sim/wind.h"

namespace pdm {

struct WindTurnInput {
  double x_m = 0.0, y_m = 0.0;  // ground position at the start of the turn
  double heading_rad = 0.0;     // air heading, from east counter-clockwise
  double radius_m = 0.0;        // horizontal radius of the turn in the air mass
  double rate_radps = 0.0;      // |heading rate| (g tan(phi) / v)
  double horizontal_speed_mps = 0.0;  // v cos(gamma)
  WindVector wind;
  double target_x_m = 0.0, target_y_m = 0.0;
  // sin and cos of heading_rad when the caller has them (the Newton solver then needs no sine of its own).
  bool trig_known = false;
  double sin_heading = 0.0, cos_heading = 0.0;
};

struct WindTurn {
  bool found = false;         // no roll-out point within one full circle
  double turn_rad = 0.0;
  double straight_m = 0.0;  // ground length of the crabbed straight to the target
  double ground_speed_mps = 0.0;
  [[nodiscard]] double duration_s(const WindTurnInput& in) const {
    return turn_rad / in.rate_radps + straight_m / ground_speed_mps;
  }
};

enum class TurnSolver { Newton, Reference };

// The first roll-out within one circle turning in direction `sign` (+1 left, -1 right).
[[nodiscard]] WindTurn windTurnToward(const WindTurnInput& in, int sign,
                                      TurnSolver solver = TurnSolver::Newton);

}  // namespace pdm
