// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Hash of a route or prefix (a sequence of waypoint ids) for the unordered containers of the evaluator's
// cache and the planners' memos: FNV-1a over the ids. Stateless.
#include <cstddef>
#include <vector>

namespace pdm {

struct RouteHash {
  std::size_t operator()(const std::vector<int>& route) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (int id : route) h = (h ^ static_cast<std::size_t>(id)) * 1099511628211ull;
    return h;
  }
};

}  // namespace pdm
