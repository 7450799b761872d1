// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Anytime heuristic `beam`: beam search over route prefixes on the cached evaluator, then local search on
// the best routes found, repeated with a doubling beam width until the widest pass or the stop condition.
// A child costs one forward leg and one return leg (its completion, a counted call); children are ranked by
// reward plus a margin term, the budget share their completion leaves. Deterministic, no proof of
// optimality. One solve() at a time per instance.
#include "planning/planner.h"
#include "planning/planner_registry.h"

namespace pdm {

class BeamSearchPlanner : public Planner {
 public:
  struct Options {
    int width = 4;                // W of the first pass; each further pass doubles it
    int max_width = 256;          // the widest pass
    bool local_search = true;     // improve the best routes after every pass
    int polish = 3;               // how many of the best routes (distinct waypoint sets) each pass improves
    // lambda in score = R + lambda * rho * m, where m is the margin the child's completion leaves and rho the
    // median reward earned per unit of margin used by the children of the same depth.
    double margin_weight = 1.0;
    // Skip children that the admissible bounds of planning/route_bounds.h prove cannot beat the best route
    // (or get home at all), without flying their leg.
    bool bounds = true;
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
