// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The orienteering problem a heuristic searches on a rung's fast model (mission/flight_model.h): the
// waypoints as nodes 0..n-1 (in scenario order) with their rewards, the start state as node n (legs leave it,
// none enter it), the end node, the open nodes (the problem's candidates), every leg's static cost
// (legCostLowerBounds(): the kinematic point's lengths, the simulator's heading-free energy bounds) and each
// node's nearest neighbours. Built once per solve; immutable afterwards, thread-safe.
#include <cstddef>
#include <vector>

#include "mission/flight_model.h"
#include "mission/replanning_problem.h"

namespace pdm {

class SurrogateGraph {
 public:
  SurrogateGraph(const ReplanningProblem& problem, const FlightModel& model, std::size_t neighbours = 12);

  [[nodiscard]] std::size_t size() const { return n_; }  // waypoints; the start is node size()
  [[nodiscard]] std::size_t start() const { return n_; }
  [[nodiscard]] std::size_t end() const { return end_; }
  // The cost of the leg from node `from` (a waypoint, or start()) to waypoint `to`.
  [[nodiscard]] double cost(std::size_t from, std::size_t to) const { return cost_[from * n_ + to]; }
  [[nodiscard]] double reward(std::size_t node) const { return reward_[node]; }
  [[nodiscard]] int id(std::size_t node) const { return ids_[node]; }
  [[nodiscard]] const std::vector<std::size_t>& open() const { return open_; }
  // The open nodes nearest to `node` by cost(node, .) + cost(., node), nearest first.
  [[nodiscard]] const std::vector<std::size_t>& neighbours(std::size_t node) const { return near_[node]; }
  [[nodiscard]] double meanOpenReward() const { return mean_reward_; }
  [[nodiscard]] double minPositiveReward() const { return min_reward_; }

 private:
  std::size_t n_ = 0, end_ = 0;
  std::vector<double> cost_;  // (n + 1) x n
  std::vector<double> reward_;
  std::vector<int> ids_;
  std::vector<std::size_t> open_;
  std::vector<std::vector<std::size_t>> near_;
  double mean_reward_ = 1.0, min_reward_ = 1.0;
};

}  // namespace pdm
