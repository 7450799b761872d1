// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The simulator rung's leg cost bounds by heading sector (mission/heading_sector_costs.h): for each leg from
// a candidate reached with a heading in a sector, the larger of the heading-free energy bound
// (planning/leg_cost_bound.h) and the heading-aware one over the sector (planning/heading_leg_bound.h: the
// turn and helix circles the leg planner must fly), and the sectors the leg's arrival interval covers; from
// the start state, the almost exact bound of the leg it will fly. Calm air only: the heading-aware bounds
// are calm-air geometry, so in wind or gusts there is no table (std::nullopt). Built on `pool` when given;
// the result does not depend on its thread count.
#include <optional>

#include "mission/heading_sector_costs.h"
#include "mission/replanning_problem.h"
#include "parallel/worker_pool.h"

namespace pdm {

[[nodiscard]] std::optional<HeadingSectorCosts> headingSectorMatrix(const ReplanningProblem& problem,
                                                                    int sectors, WorkerPool* pool = nullptr);

}  // namespace pdm
