// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Anytime heuristic `lns`: large neighbourhood search for the orienteering problem on the fast model of the
// rung the evaluator flies (mission/flight_model.h: its static leg costs and its budget), every better route
// it finds then checked by the evaluator. On the kinematic rung the fast model is the truth, so a route is
// evaluated once, when it beats the best; on the simulator the leg costs are lower bounds, and a route the
// evaluator refuses lowers the capacity the search keeps to (docs/planning.md). A fixed number of walkers
// (planning/lns_walker.h), each seeded from `seed`, make one iteration per round on the core's worker pool;
// their better routes are evaluated and offered in walker order after the round, so the result depends on
// the seed and the walker count, never on the thread count. One solve() at a time.
#include <cstdint>
#include <optional>
#include <string>

#include "planning/planner.h"
#include "planning/planner_registry.h"

namespace pdm {

class SearchContext;

class LnsPlanner : public Planner {
 public:
  struct Options {
    std::uint64_t seed = 1;
    int walkers = 2;    // independent search trajectories (the result depends on it, not on threads)
    int threads = 0;    // worker threads (0: every hardware thread)
    long rounds = 0;    // rounds at most (0: until `patience` rounds pass without a better route)
    long patience = 0;  // 0: 2000 + 40 x the number of candidates
    double removal_share = 0.3;
    double noise = 0.25;
    long max_calls = -1;  // evaluator calls this search may spend (-1: no limit); for a warm start
    [[nodiscard]] std::optional<std::string> problem() const;
  };

  LnsPlanner() = default;
  explicit LnsPlanner(const Options& options) : options_(options) {}

  [[nodiscard]] std::string name() const override { return "lns"; }
  PlanResult solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                   ProgressSink* progress) override;
  // Runs the search on a context another planner owns (its routes are offered there); returns the rounds.
  static long search(SearchContext& ctx, const Options& options, const StopCondition& stop);
  [[nodiscard]] static Options optionsFrom(const PlannerParams& params);

 private:
  Options options_;
};

[[nodiscard]] PlannerInfo lnsPlannerInfo();

}  // namespace pdm
