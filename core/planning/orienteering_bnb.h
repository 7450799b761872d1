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
#include "planning/orienteering_symmetry.h"

namespace pdm {

class OrienteeringBranchAndBound {
 public:
  using Symmetry = OrienteeringSymmetry;  // planning/orienteering_symmetry.h
  // Where a node's branching decisions are invariant under some of `symmetries`, it branches on an orbit:
  // a node in, or it and its images all out, since the image of every path of the second kind is a path of
  // the first.
  explicit OrienteeringBranchAndBound(OrienteeringLp& lp, std::vector<Symmetry> symmetries = {})
      : lp_(lp), symmetries_(std::move(symmetries)) {}

  struct Answer {
    double bound = 0.0;           // >= every path's reward after the start (or = floor when none beats it)
    bool complete = false;        // the search finished: `bound` is exact (or nothing beats the floor)
    long nodes = 0;               // branch-and-bound nodes solved
    int symmetries = 0;           // of those given, how many map the root onto itself (orbital branching)
    OrienteeringLp::Result root;  // the relaxation at the root (for its first-arc bounds)
    double root_s = 0.0;          // wall time of the root's cut loop (reported, never decided on)
  };
  // `query`: the root (its cutoff is ignored). `floor`: only paths collecting more than this matter (the
  // best known); `round_down`: what a sum of rewards can be at most, given a bound (the identity without).
  Answer solve(const OrienteeringLp::Query& query, double floor, long node_limit,
               const std::function<double(double)>& round_down);
  // The root's cut loop runs at most this many rounds (0, the default: 4 x the query's max_rounds). A
  // priced LP's rounds are cheap, and a certificate's root bound is worth running to convergence.
  void setRootRounds(int rounds) { root_rounds_ = rounds; }

 private:
  OrienteeringLp& lp_;
  std::vector<Symmetry> symmetries_;
  int root_rounds_ = 0;
};

}  // namespace pdm
