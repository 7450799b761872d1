// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Cuts a leg from the present state to a target waypoint into constant segments (docs/simulator.md#forces-power-and-current):
// change speed to the target's airspeed (level), turn at the target's bank in the quicker direction until
// the heading points at the target along the circle's tangent (flying straight first when the target lies
// inside the circle), then fly straight to it. The altitude change is spread over turn and straight at a
// constant flight-path angle within the climb and descent limits, with helix circles when more is needed.
// In a steady wind (the forecast, or a sample's mean) the circles drift and the turn rolls out where the
// ground velocity points at the target (sim/wind_turn.h); lengths and angles are then those of the air path.
// Stateless apart from the borrowed vehicle model; safe to call from many threads.
#include "sim/waypoint.h"
#include "model/vehicle_model.h"
#include "sim/flight_segment.h"
#include "sim/vehicle_state.h"
#include "sim/wind.h"
#include "sim/wind_turn.h"

namespace pdm {

class LegPlanner {
 public:
  // `solver`: how the roll-out of a turn in wind is found (sim/wind_turn.h; the same turn either way).
  LegPlanner(const VehicleModel& model, double home_alt_amsl_m, WindVector wind = {},
             TurnSolver solver = TurnSolver::Newton)
      : model_(&model), home_alt_m_(home_alt_amsl_m), wind_(wind), solver_(solver) {}

  [[nodiscard]] LegPlan plan(const VehicleState& start, const Waypoint& target) const;

  // Steepest climb the drive allows at a speed and bank (thrust margin over drag), capped by gamma_max.
  [[nodiscard]] double climbLimit(double airspeed_mps, double bank_rad, double altitude_amsl_m,
                                  const DriveConfig& drive) const;
  // Steepest descent flown with thrust >= 0 (the glide angle), capped by gamma_max.
  [[nodiscard]] double descentLimit(double airspeed_mps, double altitude_amsl_m) const;

 private:
  const VehicleModel* model_;
  double home_alt_m_;
  WindVector wind_;
  TurnSolver solver_;
};

}  // namespace pdm
