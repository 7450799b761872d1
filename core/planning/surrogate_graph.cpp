// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/surrogate_graph.h"

#include <algorithm>
#include <unordered_map>

namespace pdm {

SurrogateGraph::SurrogateGraph(const ReplanningProblem& problem, const FlightModel& model,
                               std::size_t neighbours) {
  const auto& wps = problem.scenario.waypoints;
  n_ = wps.size();
  std::unordered_map<int, std::size_t> index;
  for (std::size_t i = 0; i < n_; ++i) {
    ids_.push_back(wps[i].id);
    reward_.push_back(wps[i].reward);
    index.emplace(wps[i].id, i);
  }
  end_ = index.at(problem.terminals.front());
  const LegCostMatrix legs = model.legCostLowerBounds();
  cost_.assign((n_ + 1) * n_, 0.0);
  for (std::size_t i = 0; i <= n_; ++i)
    for (std::size_t j = 0; j < n_; ++j)
      cost_[i * n_ + j] = legs.leg(i == n_ ? LegCostMatrix::kStart : ids_[i], ids_[j]);
  double sum = 0.0;
  min_reward_ = 0.0;
  for (int id : problem.candidates) {
    const auto it = index.find(id);
    if (it == index.end()) continue;
    open_.push_back(it->second);
    const double r = reward_[it->second];
    sum += r;
    if (r > 0.0 && (min_reward_ == 0.0 || r < min_reward_)) min_reward_ = r;
  }
  mean_reward_ = open_.empty() ? 1.0 : std::max(1e-9, sum / static_cast<double>(open_.size()));
  if (min_reward_ <= 0.0) min_reward_ = 1.0;
  near_.assign(n_ + 1, {});
  for (std::size_t i = 0; i <= n_; ++i) {
    std::vector<std::pair<double, std::size_t>> by;
    for (std::size_t j : open_)
      if (j != i) by.emplace_back(cost(i, j) + (i < n_ ? cost(j, i) : cost(j, end_)), j);
    const std::size_t k = std::min(neighbours, by.size());
    std::partial_sort(by.begin(), by.begin() + static_cast<long>(k), by.end());
    for (std::size_t t = 0; t < k; ++t) near_[i].push_back(by[t].second);
  }
}

}  // namespace pdm
