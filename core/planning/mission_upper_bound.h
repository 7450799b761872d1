// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A certificate for a whole mission (docs/planning.md section 17): an upper bound on the reward of every
// route of a problem that the rung lets land, from the orienteering LP (planning/orienteering_lp.h) whose
// arc costs are the rung's admissible leg cost lower bounds (FlightModel::certificateLegCosts: the
// simulator's heading-free energy bounds, the kinematic point's lengths) and whose capacity is the start
// state's cost budget (FlightModel::costBudget: the pack's energy above its floor), tightened by a bounded
// branch and bound (planning/orienteering_bnb.h). Every route that lands spends no more than the budget on
// legs that each cost at least their bound, so it is a path of the relaxation: the bound holds for it. With
// MissionBoundOptions::heading_sectors the graph holds each candidate once per heading sector, its legs
// priced by the rung's bounds by sector (FlightModel::headingSectorCosts: turns and helix circles).
// Dropping the other limits (voltage, temperatures, geofence) only loosens it. Pure function; builds its
// own LP, so calls may run on several threads at once.
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "mission/flight_model.h"
#include "mission/replanning_problem.h"

namespace pdm {

struct MissionUpperBound {
  // >= the reward (the start's included) of every route that lands; = `floor` when the branch and bound
  // proved that none beats it.
  double bound = std::numeric_limits<double>::infinity();
  double root_bound = std::numeric_limits<double>::infinity();  // the LP relaxation at the root alone
  bool complete = false;        // the branch and bound finished: `bound` is the relaxation's integer optimum
  long nodes = 0;               // branch-and-bound nodes solved
  bool root_converged = false;  // the root's cut loop ended with no cut violated and no arc left to price
  double root_s = 0.0;          // wall time of the root's cut loop (reported only)
  bool priced = false;          // the LP priced its arcs (OrienteeringLp::Options::pricing_from_nodes)
  long columns = 0;             // arc columns of the first LP when the search ended
  long arcs = 0;                // arcs some path may fly: the full LP's columns
  int sectors = 0;              // heading sectors of the relaxation's graph (0: heading-free)
};

struct MissionBoundOptions {
  // Only routes collecting more than this matter (the best known): the search closes what cannot beat it.
  double floor = -std::numeric_limits<double>::infinity();
  long node_limit = 2000;  // branch-and-bound nodes at most
  // Asked between LP rounds and branch-and-bound nodes: true ends the search with the bound reached so far.
  std::function<bool()> stop_requested;
  // Arc pricing from this many relaxation nodes on. Lower than OrienteeringLp's default: on the simulator's
  // leg bounds it pays from 50 waypoints on (docs/planning.md section 17).
  std::size_t pricing_from_nodes = 40;
  // Cut rounds of the root's loop at most (0: the branch and bound's default, 4 x a node's).
  int root_rounds = 4000;
  // Optional: a route known to fly (waypoint ids after the start), whose arcs a priced LP starts with.
  std::vector<int> known_route;
  // Q > 0: each candidate in one copy per heading sector of 360 / Q degrees, its legs' costs the rung's
  // bounds by sector (FlightModel::headingSectorCosts: turns and helix circles priced), where the rung has
  // them; 0, or a rung without them: the heading-free graph.
  int heading_sectors = 0;
  int threads = 1;  // to build the sector costs (the bound does not depend on it)
};

[[nodiscard]] MissionUpperBound missionUpperBound(const ReplanningProblem& problem, const FlightModel& model,
                                                  const MissionBoundOptions& options = {});

}  // namespace pdm
