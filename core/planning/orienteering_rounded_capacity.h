// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The rounded capacity cut of the orienteering LP (planning/orienteering_lp.h): every path from the
// start to the end within a resource's capacity C has at most K arcs, K the most arcs a walk from the start
// to the end within C has (a path is a walk), found by a dynamic programme over the number of arcs:
// sum_a x_a <= K over the arcs some such path may fly. It is the Chvatal-Gomory rounding of the capacity
// row by the cheapest arc (K <= floor(C / c_min)) lifted by the walks' structure: on a lattice whose steps
// change a parity, K is below what the rounding alone gives (Chao's set at budget 30: the capacity pays
// for 21.2 diagonal steps, a path takes 20, and the LP had used 21.2). Weighted versions (w_a =
// floor(c_a / v) for the support's costs v) were measured and never bound (docs/planning.md section 13).
// Pure functions on plain vectors (the memo aside); thread-safe on distinct memos.
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace pdm {

struct RoundedCapacityCut {
  std::vector<std::pair<std::size_t, double>> terms;  // (arc i * n + j, whole coefficient > 0)
  double rhs = 0.0;
};

// The right-hand sides already computed, by (start, capacity): they depend on the LP's arcs and costs, not
// on its solution, so an LP keeps one for its arcs (not thread-safe).
struct RoundedCapacityMemo {
  std::map<std::pair<std::size_t, double>, double> most_arcs;
};

// `arc_value`: x of the LP solution (n x n row-major); `in_lp`: the arcs the LP has (every other arc is on
// no path the caller cares about); `cost`, `shortest`: one resource's arc costs and their shortest-path
// closure (n x n); `capacity`: C with its rounding slack. The cut when the LP solution violates it by more
// than `tolerance` (at most `limit`, so none or one).
[[nodiscard]] std::vector<RoundedCapacityCut> separateRoundedCapacity(
    std::size_t n, const std::vector<double>& arc_value, const std::vector<char>& in_lp,
    const std::vector<double>& cost, const std::vector<double>& shortest, std::size_t start, std::size_t end,
    double capacity, double tolerance, std::size_t limit, RoundedCapacityMemo* memo = nullptr);

}  // namespace pdm
