// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// First-improvement hill climbing on one feasible route, each move flown through the RouteArchive (a
// distinct route costs one call, its shared prefix no legs). Reward first: insert an unvisited waypoint, or
// swap one out for a better one; else reorder (or-opt, swap, 2-opt) to raise the margin for the next insert.
// Only moves that a flight-time estimate finds affordable, and that the admissible bound where they leave
// the current route does not rule out, are flown. Borrows its inputs; not thread-safe.
#include <functional>
#include <utility>
#include <vector>

#include "mission/replanning_problem.h"
#include "planning/flight_time_estimate.h"
#include "planning/route_archive.h"

namespace pdm {

class RouteLocalSearch {
 public:
  // An upper bound on the reward of every feasible route that starts with `prefix` and then flies to `next`
  // (+inf when unknown); -inf when no such route gets home.
  using ChildBound = std::function<double(const std::vector<int>& prefix, int next)>;

  // Borrows its arguments for its lifetime; `bound` may be empty.
  RouteLocalSearch(RouteArchive& archive, const ReplanningProblem& problem, const FlightTimeEstimate& times,
                   ChildBound bound = {});

  // The local optimum reached from `route` (feasible, ending at home), or the best route so far when the
  // search must stop.
  std::vector<int> improve(const std::vector<int>& route);
  [[nodiscard]] bool stopped() const { return stopped_; }
  [[nodiscard]] long acceptedMoves() const { return accepted_; }

 private:
  struct Current {
    std::vector<int> body;  // the route without its final terminal
    int end = 1;            // that terminal (home or a rally point)
    double reward = 0.0;
    double margin = 0.0;
    double time_s = 0.0;  // estimated flight time of body + home
  };

  bool insertMove(Current& cur);
  bool replaceMove(Current& cur);
  bool reorderMove(Current& cur);
  // Flies `body` + each terminal (home, rally points) and takes the best when it is feasible and better: more
  // reward, or (when `same_reward`)
  // the same reward and a margin larger by kMarginStep.
  bool tryMove(Current& cur, const std::vector<int>& body, bool same_reward);
  // Whether a change of the estimated flight time by `extra_s` may still leave a feasible route, assuming
  // the margin is used at the route's average rate.
  [[nodiscard]] bool affordable(const Current& cur, double extra_s) const;
  // Insertion places for `id` in `body`, cheapest detour first, with their extra time.
  [[nodiscard]] std::vector<std::pair<std::size_t, double>> insertionPlaces(const std::vector<int>& body,
                                                                            int id) const;
  [[nodiscard]] double reward(int id) const;
  [[nodiscard]] std::vector<int> unvisited(const std::vector<int>& body) const;

  RouteArchive& archive_;
  const ReplanningProblem& problem_;
  const FlightTimeEstimate& times_;
  ChildBound bound_;
  bool stopped_ = false;
  long accepted_ = 0;
};

}  // namespace pdm
