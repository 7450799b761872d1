// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The exchange neighbourhood of an orienteering route (the classic OP heuristics' exchange step: Chao,
// Golden and Wasil 1996; Vansteenwegen et al. 2009): one visited waypoint replaced by an unvisited one worth
// more, put where the one it replaces was or at its own cheapest place, priced by the rung's fast model
// (planning/planned_route.h). A ratio-greedy repair seldom makes such a move: after a removal it re-inserts
// what is cheapest per joule, often the waypoint it removed, not a dearer one worth more. Plain function on
// the caller's PlannedRoute (whose leg memo is one thread's); units: joules of the fast model.
#include <cstddef>
#include <functional>
#include <vector>

#include "planning/planned_route.h"

namespace pdm {

struct ExchangeMove {
  std::vector<int> body;     // the route's waypoints after the exchange (home excluded)
  double reward_gain = 0.0;  // reward of the one put in minus the one taken out (> 0)
  double energy_j = 0.0;     // the model's energy of the new route
};

// The exchanges of `plan` with the waypoints of `unvisited` that gain reward and whose new route, after
// `reorder` (the caller's reordering moves, which may shorten it), the model prices within `capacity_j`;
// at most `max_moves`, the least energy first. `plan` is used as scratch and left as it was given.
[[nodiscard]] std::vector<ExchangeMove> exchangeMoves(PlannedRoute& plan, const std::vector<int>& unvisited,
                                                      const std::function<double(int)>& reward,
                                                      const std::function<void(PlannedRoute&)>& reorder,
                                                      double capacity_j, std::size_t max_moves);

}  // namespace pdm
