// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Arc pricing (column generation) for the orienteering LP of planning/orienteering_lp.h: which arcs a large
// LP starts with, the reduced cost of every arc (with a column or not) under the LP's row multipliers, and
// which absent arcs to add. An absent arc is a column held at 0: the weak-duality bound counts it as any
// column (its term max(0, d) over its box [0, 1]), so the bound stays admissible while arcs are missing.
// Free functions on plain vectors (no CLP: orienteering_lp.cpp is the one file that includes it); arc
// vectors are n x n row-major (from, to).
#include <cstddef>
#include <vector>

namespace pdm {

// The multipliers of the rows an arc appears in (the sign already that of the bound: d = r - A^T pi).
struct ArcDuals {
  std::vector<double> out, in;   // per node: of its out-degree row, of its in-degree row
  std::vector<double> resource;  // per resource row
  struct Cut {
    const std::vector<char>* member = nullptr;  // S, per node
    bool inner = true;  // true: the arcs within S have coefficient 1; false: those entering S from outside
    double pi = 0.0;
  };
  std::vector<Cut> cuts;  // those with a nonzero multiplier only
};

// d_ij = 0 - pi_out(i) - pi_in(j) - sum_r cost_r(ij) pi_r - sum of the cuts holding ij, for every
// `candidate` arc (0 elsewhere). `cost`: per resource, the n x n arc costs.
[[nodiscard]] std::vector<double> arcReducedCosts(std::size_t n,
                                                  const std::vector<const std::vector<double>*>& cost,
                                                  const std::vector<char>& candidate, const ArcDuals& duals);

// The arcs a priced LP starts with: of the `candidate` ones, each node's `per_node` cheapest outgoing and
// incoming arcs by `cost` (one resource's), every arc into `end` (so a path reaches it from anywhere the
// first round can be) and every arc `extra` marks (a known route's, which keeps the restricted LP feasible).
[[nodiscard]] std::vector<char> initialArcs(std::size_t n, const std::vector<double>& cost,
                                            const std::vector<char>& candidate, std::size_t end,
                                            std::size_t per_node, const std::vector<char>& extra);

// Of the arcs `allowed` marks (absent from the LP, yet flyable by a path of the query), those whose reduced
// cost exceeds `tolerance`: they could raise the LP's value, and each lifts the bound by its d. The most
// promising first, at most `cap` of them.
[[nodiscard]] std::vector<std::size_t> arcsToPrice(const std::vector<double>& reduced_cost,
                                                   const std::vector<char>& allowed, double tolerance,
                                                   std::size_t cap);

}  // namespace pdm
