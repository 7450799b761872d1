// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The simulator rung's leg cost bounds by heading sector (mission/heading_sector_costs.h): for each leg from
// a candidate reached with a heading in a sector, the heading-aware energy bound over the sector
// (planning/heading_leg_bound.h: the turn and helix circles the leg planner must fly; the certificate's
// graph takes the larger of it and the heading-free one), and the sectors the leg's arrival interval meets;
// from the start state, the almost exact bound of the leg it will fly. Calm air only: the heading-aware
// bounds are calm-air geometry, so in wind or gusts there is no table (std::nullopt). Built on `pool` when
// given; the result does not depend on its thread count.
#include <optional>

#include "mission/heading_sector_costs.h"
#include "mission/replanning_problem.h"
#include "parallel/worker_pool.h"
#include "planning/leg_cost_bound.h"

namespace pdm {

// `legs`: the heading-free bound the heading-aware one rests on (built on `problem`; the certificate's is
// LegCostBound::tightest(), held against FlightModel::certificateBudget).
[[nodiscard]] std::optional<HeadingSectorCosts> headingSectorMatrix(const ReplanningProblem& problem,
                                                                    const LegCostBound& legs, int sectors,
                                                                    WorkerPool* pool = nullptr);

}  // namespace pdm
