// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The simulator rung's static leg costs (mission/flight_model.h, legCostLowerBounds()): the heading-free
// lower bound of planning/leg_cost_bound.h on every leg's energy in joules, tabulated by waypoint id once per
// problem (and from the start state): what heuristics rank many insertions with before pricing the few best
// with the kinematic model. Pure function; the table is immutable and thread-safe.
#include "mission/leg_cost_matrix.h"
#include "mission/replanning_problem.h"
#include "planning/leg_cost_bound.h"

namespace pdm {

// Joules per leg; 0 where the leg cannot be flown from the start state. `legs`: the bound to tabulate
// (built on `problem`; the certificate's is LegCostBound::tightest()).
[[nodiscard]] LegCostMatrix legEnergyMatrix(const ReplanningProblem& problem, const LegCostBound& legs);
// The heuristics' table: the default bound's.
[[nodiscard]] LegCostMatrix legEnergyMatrix(const ReplanningProblem& problem);

}  // namespace pdm
