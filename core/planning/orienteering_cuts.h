// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The separation of planning/orienteering_lp.h's cuts, apart from the LP solver: generalised subtour
// elimination constraints found by maximum flow from the start on the LP's arc values (a node k that the
// start cannot send y_k to leaves a set S it cannot reach enough: x(delta^-(S)) < y_k), and cover
// inequalities sum_{i in S} y_i <= |S| - 1 for pairs and triples of nodes that no path from the start to the
// end can visit together within a resource's capacity (shortest paths bound every leg between them, so the
// test is exact for lower-bounding costs). Pure functions on plain vectors; thread-safe.
#include <cstddef>
#include <vector>

namespace pdm {

struct SubtourSet {
  std::vector<char> member;  // S (never the start)
  std::size_t k = 0;         // the node of S whose y the flow into S falls short of
};

// `arc_value(i, j)`: x_ij of the LP solution, as an n x n row-major table (the diagonal unused); `y`: per
// node. Sets are restricted to the `alive` nodes (the others are fixed to 0, so the cut holds all the same).
[[nodiscard]] std::vector<SubtourSet> separateSubtours(std::size_t n, const std::vector<double>& arc_value,
                                                       const std::vector<double>& y, std::size_t start,
                                                       const std::vector<char>& alive, double tolerance);

// The least any path start -> ... -> end through every node of `nodes` (two or three, in some order) costs,
// with `shortest` the costs closed under shortest paths (n x n).
[[nodiscard]] double leastCostThrough(const std::vector<double>& shortest, std::size_t n, std::size_t start,
                                      std::size_t end, const std::vector<std::size_t>& nodes);

// Pairs, then (when no pair is violated) triples of nodes with y_i > 0 whose sum of y exceeds |S| - 1 by
// `tolerance` and which no path can visit together within some resource's capacity. At most `limit`, most
// violated first.
[[nodiscard]] std::vector<std::vector<std::size_t>> separateCovers(
    std::size_t n, const std::vector<double>& y, std::size_t start, std::size_t end,
    const std::vector<std::vector<double>>& shortest, const std::vector<double>& capacity, double tolerance,
    std::size_t limit);

}  // namespace pdm
