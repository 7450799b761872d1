// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The candidates a route prefix has not visited yet, in the candidates' order (each planner orders its
// candidates its own way). Linear in both: prefixes are short.
#include <algorithm>
#include <vector>

namespace pdm {

[[nodiscard]] inline std::vector<int> unvisitedCandidates(const std::vector<int>& candidates,
                                                          const std::vector<int>& prefix) {
  std::vector<int> open;
  for (int id : candidates)
    if (std::find(prefix.begin(), prefix.end(), id) == prefix.end()) open.push_back(id);
  return open;
}

}  // namespace pdm
