// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Symmetries of an orienteering instance, for the orbital branching of planning/orienteering_bnb.h: an
// involution sigma of the nodes (sigma(sigma(i)) = i, not the identity) that keeps every reward and either
// fixes the start and the end and every arc cost (cost(i, j) == cost(sigma i, sigma j)), a mirror; or swaps
// the start and the end and keeps every cost of the reversed arc (cost(i, j) == cost(sigma j, sigma i)),
// a reversal. Either maps every path from the start to the end to one of the same reward and cost (the
// reversal read backwards), so a search may keep one of the two. Found by a bounded backtracking search (no
// symmetry is reported when it runs out, which is always safe). Pure function; thread-safe.
#include <cstddef>
#include <vector>

namespace pdm {

// `costs`: per resource, n x n row-major (+inf: no arc). Returns sigma (n entries), or empty when the search
// finds no such involution within `step_limit` assignments.
struct OrienteeringSymmetry {
  std::vector<std::size_t> sigma;  // per node, its image
  bool reversed = false;           // a reversal (swaps the start and the end), else a mirror
};

// The mirror, the reversal and, when both exist and their product is an involution, the product (a
// reversal): what the instance has of the four-element group of a figure symmetric about two axes.
[[nodiscard]] std::vector<OrienteeringSymmetry> findSymmetries(const std::vector<double>& rewards,
                                                               const std::vector<std::vector<double>>& costs,
                                                               std::size_t start, std::size_t end);

[[nodiscard]] std::vector<std::size_t> findMirrorSymmetry(const std::vector<double>& rewards,
                                                          const std::vector<std::vector<double>>& costs,
                                                          std::size_t start, std::size_t end, bool reversed,
                                                          long step_limit = 200000);

}  // namespace pdm
