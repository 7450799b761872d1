// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The orienteering optimum by exhaustive dynamic programming (Held-Karp), for tests of the planners and the
// LP branch and bound on instances of up to ~18 points: the least length from the start (point 0) through
// a subset of the candidates (every point but the start and the end) to each last one, then the best
// reward of a subset whose completion to the end fits the budget. Rewards of the start and the end count.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace pdm::test {

// `length`: n x n row-major; `reward`: per point; `end` in [0, n) (0: a cycle). -inf when nothing fits.
inline double heldKarpOptimum(const std::vector<double>& length, const std::vector<double>& reward,
                              std::size_t end, double budget) {
  const std::size_t n = reward.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> cand;
  for (std::size_t i = 1; i < n; ++i)
    if (i != end) cand.push_back(i);
  const std::size_t m = cand.size();
  std::vector<double> dp((std::size_t{1} << m) * m, inf);
  for (std::size_t j = 0; j < m; ++j) dp[(std::size_t{1} << j) * m + j] = length[cand[j]];
  const double base = reward[0] + (end == 0 ? 0.0 : reward[end]);
  double best = length[end] <= budget ? base : -inf;
  for (std::size_t mask = 1; mask < (std::size_t{1} << m); ++mask)
    for (std::size_t j = 0; j < m; ++j) {
      const double d = dp[mask * m + j];
      if (!(mask >> j & 1) || d == inf) continue;
      if (d + length[cand[j] * n + end] <= budget) {
        double r = base;
        for (std::size_t k = 0; k < m; ++k)
          if (mask >> k & 1) r += reward[cand[k]];
        best = std::max(best, r);
      }
      for (std::size_t k = 0; k < m; ++k)
        if (!(mask >> k & 1)) {
          double& next = dp[(mask | std::size_t{1} << k) * m + k];
          next = std::min(next, d + length[cand[j] * n + cand[k]]);
        }
    }
  return best;
}

}  // namespace pdm::test
