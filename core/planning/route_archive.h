// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The completions (prefix + home) a heuristic planner has met, memoised so that a route met twice costs one
// simulator call, with the feasible ones ranked by reward, then margin. The margin of a flight is the smaller
// of the shares of the start energy index and start health index left at its end (1 = nothing used): the
// budget a route leaves for more waypoints. Every call goes through the SearchContext, which counts it and
// keeps the best route. Owned by one solve(); not thread-safe.
#include <cstddef>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "planning/search_context.h"
#include "sim/route_hash.h"

namespace pdm {

class RouteArchive {
 public:
  struct Entry {
    std::vector<int> route;  // ending at home
    double reward = 0.0;
    double margin = 0.0;
  };

  explicit RouteArchive(SearchContext& ctx);

  // The evaluation of `route` (ending at home); a repeat is answered from the memo without a call. nullptr
  // when the search must stop: nothing is evaluated once the stop condition holds. Pointers stay valid.
  const Evaluation* evaluate(const std::vector<int>& route);
  // body + t for each of the problem's terminals t (home alone without rally points), each as evaluate();
  // the best (SearchContext::betterCompletion) with its route in *route; nullptr when the search must stop.
  const Evaluation* evaluateCompletions(const std::vector<int>& body, std::vector<int>* route);
  // The forward legs of `prefix` (cached by the evaluator); false when the search must stop.
  bool evaluatePrefix(const std::vector<int>& prefix, Evaluation& out);

  // min(E / E_start, H / H_start) of a state: the share of the tighter budget left.
  [[nodiscard]] double margin(const VehicleState& s) const;
  // The margin of the evaluated flight's end state; -1 without one.
  [[nodiscard]] double margin(const Evaluation& e) const { return e.end ? margin(*e.end) : -1.0; }
  // The best `count` feasible completions, by reward, then margin, then the order they were met.
  [[nodiscard]] std::vector<Entry> best(std::size_t count) const;
  [[nodiscard]] std::size_t feasibleCount() const { return feasible_.size(); }

  // Marks a route as improved by local search; false if it already was.
  bool markPolished(const std::vector<int>& route) { return polished_.insert(route).second; }

 private:
  SearchContext& ctx_;
  double start_energy_index_;
  double start_health_index_;
  std::unordered_map<std::vector<int>, Evaluation, RouteHash> memo_;
  std::vector<Entry> feasible_;  // in the order met
  std::unordered_set<std::vector<int>, RouteHash> polished_;
};

}  // namespace pdm
