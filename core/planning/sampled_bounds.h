// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The admissible bounds of a node (mission/node_bounds.h, from the rung of the model ladder the problem is
// planned on: planning/route_bounds.h for the simulator) under a chance constraint (docs/uncertainty.md
// section 5): one bound source per sample, each on that sample's end state. A feasible completion must get
// home on at least K - allowed samples, all alive at the node, and its reward is within each of their bounds;
// so the node's bound is the (K - allowed)-th largest of the alive samples' bounds (-inf when fewer are
// alive), and likewise for each child; the direct return is worth flying only when enough samples may get
// home. Without a chance constraint it is exactly the problem's rung's bounds (with `options`: the completion
// table when asked for). With one, the samples' bounds are the knapsack only (a completion table per sample
// would cost K times its memory) and the margin bounds stay +inf. Built once per solve() (in parallel over
// the samples); immutable afterwards, thread-safe. A node's samples are bounded on a worker pool of the
// chance constraint's threads (one after another with its `reference` path, or while another thread uses the
// pool); each writes its own slot, so the bounds never depend on the thread count.
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "mission/node_bounds.h"
#include "mission/route_evaluator.h"
#include "parallel/worker_pool.h"

namespace pdm {

class SampledBounds {
 public:
  explicit SampledBounds(std::shared_ptr<const ReplanningProblem> problem)
      : SampledBounds(std::move(problem), BoundOptions()) {}
  SampledBounds(std::shared_ptr<const ReplanningProblem> problem, const BoundOptions& options);

  // `node`: the evaluation of the node's prefix (its end state, or its per-sample end states). `cutoff` as
  // in RouteBounds::evaluate: bounds below it may be reported as any value below it (the k-th largest keeps
  // that property, since exactly the samples whose bound reaches the cutoff report it).
  [[nodiscard]] NodeBounds evaluate(const Evaluation& node, const std::vector<int>& unvisited,
                                    double cutoff = -std::numeric_limits<double>::infinity()) const;

 private:
  std::vector<std::unique_ptr<NodeBoundSource>> bounds_;  // per sample (one without a chance constraint)
  int needed_ = 1;                                        // samples that must get home: K - allowed
  std::unique_ptr<WorkerPool> pool_;                      // null: one sample after another
  mutable std::mutex pool_mutex_;                         // one evaluate() at a time on the pool
};

}  // namespace pdm
