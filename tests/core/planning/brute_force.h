// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Brute force for the planner tests: every permutation of every subset of the candidates is flown (prefix
// + home, with the evaluator's prefix cache), and the best feasible reward reachable from every prefix is
// recorded. Exponential: only for scenarios of a handful of waypoints.
#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <vector>

#include "mission/replanning_problem.h"
#include "mission/route_evaluator.h"

namespace pdm::test {

struct BruteForceResult {
  double best_reward = -std::numeric_limits<double>::infinity();
  std::vector<int> best_route;   // the first found among the best rewards
  double best_margin = -std::numeric_limits<double>::infinity();  // the largest among the best rewards
  std::vector<int> widest_route;  // the route of best_margin
  // prefix -> the best reward of a feasible route that starts with it (-inf: none).
  std::map<std::vector<int>, double> best_from;
  // prefix -> the largest margin among those routes of reward best_from[prefix].
  std::map<std::vector<int>, double> best_margin_from;
  long routes = 0;
};

inline BruteForceResult bruteForce(const std::shared_ptr<const ReplanningProblem>& problem) {
  RouteEvaluator ev(problem);
  BruteForceResult out;
  std::vector<int> prefix;
  std::function<double()> visit = [&]() {
    double best = -std::numeric_limits<double>::infinity();
    double margin = -std::numeric_limits<double>::infinity();
    // Every terminal ends the prefix in turn: home, then the rally points (home alone without them).
    for (int end : problem->terminals) {
      std::vector<int> route = prefix;
      route.push_back(end);
      const Evaluation e = ev.evaluate(route);
      ++out.routes;
      if (e.feasible && (e.reward > best || (e.reward == best && e.margin > margin))) {
        best = e.reward;
        margin = e.margin;
      }
      if (e.feasible && e.reward > out.best_reward) {
        out.best_reward = e.reward;
        out.best_route = route;
        out.best_margin = -std::numeric_limits<double>::infinity();
      }
      if (e.feasible && e.reward == out.best_reward && e.margin > out.best_margin) {
        out.best_margin = e.margin;
        out.widest_route = route;
      }
    }
    for (int id : problem->candidates) {
      if (std::find(prefix.begin(), prefix.end(), id) != prefix.end()) continue;
      prefix.push_back(id);
      const double child = visit();
      const double child_margin = out.best_margin_from[prefix];
      prefix.pop_back();
      if (child > best || (child == best && child_margin > margin)) margin = child_margin;
      best = std::max(best, child);
    }
    out.best_from[prefix] = best;
    out.best_margin_from[prefix] = margin;
    return best;
  };
  visit();
  return out;
}

// The candidates a prefix has not visited yet, in the problem's order.
inline std::vector<int> unvisitedAfter(const ReplanningProblem& problem, const std::vector<int>& prefix) {
  std::vector<int> open;
  for (int id : problem.candidates)
    if (std::find(prefix.begin(), prefix.end(), id) == prefix.end()) open.push_back(id);
  return open;
}

}  // namespace pdm::test
