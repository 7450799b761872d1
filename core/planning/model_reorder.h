// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One reordering step of a route on a rung's fast model, for alns's walkers and their exchange descent
// (planning/alns_walker.h): or-opt (a stretch of one to three waypoints moved) and 2-opt (a stretch
// reversed) moves the heading-free leg bounds (mission/leg_cost_matrix.h) find cheaper are priced by the
// energy model (planning/planned_route.h), and the cheapest is made if clearly cheaper. Plain function on
// the caller's route (whose leg memo is one thread's); units: joules.
#include <vector>

#include "mission/leg_cost_matrix.h"
#include "planning/planned_route.h"

namespace pdm {

// True when a move was made (`plan` then holds it); the route ends at `terminal_id`.
bool reorderOnModel(PlannedRoute& plan, const LegCostMatrix& legs, int terminal_id);

}  // namespace pdm
