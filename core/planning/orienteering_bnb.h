// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Branch and bound over the LP relaxation of planning/orienteering_lp.h, in the manner of Fischetti,
// Salazar-Gonzalez and Toth (1998): best first, each node the relaxation with some nodes forced in or out
// (or, when every y is whole, an arc), cuts shared through the LP's pool. The root's cut loop runs to
// convergence; each node's reduced costs close, for its subtree, the nodes and arcs through which no path can
// beat the best so far, and those closed at the root leave the LP altogether (a smaller copy of it, with its
// pool, serves the rest of the search). It answers one question: an upper
// bound on what the best path from a start to the end collects, at most `node_limit` branch-and-bound nodes
// later (or once `query.stop_requested` says so). When the search completes the bound is the optimum itself
// (or the given floor: nothing beats it); stopped early, it is the largest bound of the nodes still open.
// Only upper bounds leave it, never paths, so a rounding slip in the LP can only loosen what it reports.
// Borrows the LP; one thread at a time.
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

#include "planning/orienteering_lp.h"

namespace pdm {

class OrienteeringBranchAndBound {
 public:
  // `mirror`: a symmetry of the instance (planning/orienteering_symmetry.h) or empty. Where a node's
  // branching decisions are mirror-invariant, it branches on an orbit: a node (or an arc) in, or it and its
  // image both out, since the mirror image of every path of the second kind is a path of the first.
  explicit OrienteeringBranchAndBound(OrienteeringLp& lp, std::vector<std::size_t> mirror = {})
      : lp_(lp), mirror_(std::move(mirror)) {}

  struct Answer {
    double bound = 0.0;           // >= every path's reward after the start (or = floor when none beats it)
    bool complete = false;        // the search finished: `bound` is exact (or nothing beats the floor)
    long nodes = 0;               // branch-and-bound nodes solved
    bool mirrored = false;        // the root was mirror-invariant: orbital branching was used
    OrienteeringLp::Result root;  // the relaxation at the root (for its first-arc bounds)
  };
  // `query`: the root (its cutoff is ignored). `floor`: only paths collecting more than this matter (the
  // best known); `round_down`: what a sum of rewards can be at most, given a bound (the identity without).
  Answer solve(const OrienteeringLp::Query& query, double floor, long node_limit,
               const std::function<double(double)>& round_down);

 private:
  OrienteeringLp& lp_;
  std::vector<std::size_t> mirror_;
};

}  // namespace pdm
