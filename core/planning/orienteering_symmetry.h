// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Mirror symmetry of an orienteering instance, for the orbital branching of planning/orienteering_bnb.h:
// an involution sigma of the nodes (sigma(sigma(i)) = i, not the identity) that keeps every reward and every
// arc cost exactly (cost(i, j) == cost(sigma(i), sigma(j)) for every resource), and fixes the end. Then the
// mirror image of a path that fixes the start is a path of the same reward and cost, so a search may keep one
// of the two. Found by a bounded backtracking search (no symmetry is reported when it runs out, which is
// always safe). Pure function; thread-safe.
#include <cstddef>
#include <vector>

namespace pdm {

// `costs`: per resource, n x n row-major (+inf: no arc). Returns sigma (n entries), or empty when the search
// finds no such involution within `step_limit` assignments.
[[nodiscard]] std::vector<std::size_t> findMirrorSymmetry(const std::vector<double>& rewards,
                                                          const std::vector<std::vector<double>>& costs,
                                                          std::size_t end, long step_limit = 200000);

}  // namespace pdm
