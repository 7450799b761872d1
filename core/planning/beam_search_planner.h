// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Anytime heuristic `beam`: beam search over route prefixes on the cached evaluator, then local search on
// the best route found, repeated with a doubling beam width until the widest pass or the stop condition.
// Each level flies the children of the whole beam in the order of their admissible bounds (reward plus what
// the energy and heat budget left could buy) until W of them succeed; the return home is flown only when it
// would beat the best route. Deterministic. Reports Optimal only when a pass cut nothing. One solve() at a
// time per instance.
#include "planning/planner.h"
#include "planning/planner_registry.h"

namespace pdm {

class BeamSearchPlanner : public Planner {
 public:
  struct Options {
    int width = 8;             // W of the first pass; each further pass doubles it
    int max_width = 256;       // the widest pass
    bool local_search = true;  // improve the best routes after every pass
    int polish = 1;            // how many of the best routes (distinct waypoint sets) each pass improves
    // Order and prune children by the bounds of planning/route_bounds.h; false: fly every child and keep
    // the best W by the margin score.
    bool bounds = true;
    // lambda in the margin score R + lambda * rho * m, where m is the share of the tighter of the energy and
    // health budgets left at the child's last waypoint and rho the median reward its level earned per unit
    // of m used. Ranks children without bounds and breaks ties of equal bounds.
    double margin_weight = 1.0;
  };

  BeamSearchPlanner() : options_(Options()) {}
  explicit BeamSearchPlanner(Options options) : options_(options) {}

  [[nodiscard]] std::string name() const override { return "beam"; }
  PlanResult solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                   ProgressSink* progress) override;

  [[nodiscard]] const Options& options() const { return options_; }
  // Reads the parameters declared by beamSearchPlannerInfo().
  [[nodiscard]] static Options optionsFrom(const PlannerParams& params);

 private:
  Options options_;
};

[[nodiscard]] PlannerInfo beamSearchPlannerInfo();

}  // namespace pdm
