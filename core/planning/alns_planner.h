// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Anytime heuristic `alns` for long routes (docs/planning.md section 8: planning before take-off, 25-50
// waypoints): adaptive large neighbourhood search for the orienteering problem with the simulator as cost.
// A fixed number of walkers (planning/alns_walker.h), each seeded from `seed`, search in rounds: every round
// each walker makes one iteration, the rounds' walkers run on the core's worker pool, and the routes they
// simulated are offered to the search context in walker order afterwards; every few rounds the walkers that
// fell behind may continue from the best route (off by default: apart, they find more); where they have
// settled, the first walker descends by exchanges of one waypoint from the best route. So the result
// depends on the seed and the walker count, never on the thread count (stop conditions on calls or legs are
// looked at between rounds). One solve() at a time.
#include <cstdint>
#include <optional>
#include <string>

#include "planning/planner.h"
#include "planning/planner_registry.h"

namespace pdm {

class SearchContext;

class AlnsPlanner : public Planner {
 public:
  struct Options {
    std::uint64_t seed = 1;
    int walkers = 4;    // independent search trajectories (the result depends on it, not on threads)
    int threads = 0;    // worker threads (0: every hardware thread)
    long rounds = 0;    // rounds at most (0: until `patience` rounds pass without a better route)
    long patience = 0;  // 0: 1000 + 100 x the number of candidates
    // Rounds without a better route after which the walkers start over from new noisy constructions (the
    // best route found stays the answer); -1: a sixth of the patience; 0: never.
    long restart_after = -1;
    // Once the best route has stood a 24th of the patience, before the walkers start over and before the
    // search ends, the first walker descends by exchanges from it (planning/alns_walker.h, descend()); once
    // per best route. Not a declared parameter (false: the search as it was, for comparisons).
    bool exchange = true;
    // Rounds between the walkers' meetings at the best route (0: never; walkers that keep apart find more).
    int sync_every = 0;
    double removal_share = 0.3;
    double noise = 0.2;
    // Simulator calls this search may spend (-1: no limit); for a warm start inside another planner.
    long max_calls = -1;
    [[nodiscard]] std::optional<std::string> problem() const;
  };

  AlnsPlanner() = default;
  explicit AlnsPlanner(const Options& options) : options_(options) {}

  [[nodiscard]] std::string name() const override { return "alns"; }
  PlanResult solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                   ProgressSink* progress) override;
  // Runs the search on a context another planner owns (its routes are offered there); returns the rounds.
  static long search(SearchContext& ctx, const Options& options, const StopCondition& stop);
  [[nodiscard]] static Options optionsFrom(const PlannerParams& params);

 private:
  Options options_;
};

[[nodiscard]] PlannerInfo alnsPlannerInfo();

}  // namespace pdm
