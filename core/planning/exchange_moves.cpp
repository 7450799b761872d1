// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/exchange_moves.h"

#include <algorithm>
#include <limits>

namespace pdm {

std::vector<ExchangeMove> exchangeMoves(PlannedRoute& plan, const std::vector<int>& unvisited,
                                        const std::function<double(int)>& reward,
                                        const std::function<void(PlannedRoute&)>& reorder, double capacity_j,
                                        std::size_t max_moves) {
  const std::vector<int> body = plan.body();
  std::vector<ExchangeMove> moves;
  for (std::size_t i = 0; i < body.size(); ++i) {
    const double out_reward = reward(body[i]);
    std::vector<int> rest = body;
    rest.erase(rest.begin() + static_cast<long>(i));
    for (int u : unvisited) {
      const double gain = reward(u) - out_reward;
      if (!(gain > 0.0)) continue;
      // Where the removed one was, and the cheapest place of the route without it (by the model's
      // insertion price, which leaves out how the later legs' headings change; the whole route is
      // priced below).
      plan.set(rest);
      std::size_t cheapest = i;
      double cheapest_j = std::numeric_limits<double>::infinity();
      for (std::size_t pos = 0; pos <= rest.size(); ++pos) {
        const double delta = plan.insertionEnergy(u, pos);
        if (delta < cheapest_j) cheapest_j = delta, cheapest = pos;
      }
      ExchangeMove best;
      for (std::size_t pos : {i, cheapest}) {
        std::vector<int> next = rest;
        next.insert(next.begin() + static_cast<long>(pos), u);
        plan.set(next);
        reorder(plan);
        if (!plan.flyable() || !(plan.energy() <= capacity_j)) continue;
        if (best.body.empty() || plan.energy() < best.energy_j) best = {plan.body(), gain, plan.energy()};
      }
      if (!best.body.empty()) moves.push_back(std::move(best));
    }
  }
  plan.set(body);
  std::stable_sort(moves.begin(), moves.end(), [](const ExchangeMove& a, const ExchangeMove& b) {
    return a.energy_j != b.energy_j ? a.energy_j < b.energy_j : a.reward_gain > b.reward_gain;
  });
  if (moves.size() > max_moves) moves.resize(max_moves);
  return moves;
}

}  // namespace pdm
