// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/orienteering_pricing.h"

#include <algorithm>

namespace pdm {

std::vector<double> arcReducedCosts(std::size_t n, const std::vector<const std::vector<double>*>& cost,
                                    const std::vector<char>& candidate, const ArcDuals& duals) {
  std::vector<double> d(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t a = i * n + j;
      if (!candidate[a]) continue;
      double v = -duals.out[i] - duals.in[j];
      for (std::size_t r = 0; r < cost.size(); ++r)
        if (duals.resource[r] != 0.0) v -= (*cost[r])[a] * duals.resource[r];
      d[a] = v;
    }
  // A cut's row holds the arcs within S (inner) or those from outside into S (into), each with 1.
  std::vector<std::size_t> inside, outside;
  for (const ArcDuals::Cut& c : duals.cuts) {
    inside.clear();
    outside.clear();
    for (std::size_t v = 0; v < n; ++v) ((*c.member)[v] ? inside : outside).push_back(v);
    const std::vector<std::size_t>& from = c.inner ? inside : outside;
    for (std::size_t i : from)
      for (std::size_t j : inside)
        if (i != j && candidate[i * n + j]) d[i * n + j] -= c.pi;
  }
  return d;
}

std::vector<char> initialArcs(std::size_t n, const std::vector<double>& cost,
                              const std::vector<char>& candidate, std::size_t end, std::size_t per_node,
                              const std::vector<char>& extra) {
  std::vector<char> keep(n * n, 0);
  for (std::size_t a = 0; a < keep.size(); ++a)
    keep[a] = candidate[a] && ((a % n) == end || (a < extra.size() && extra[a])) ? 1 : 0;
  std::vector<std::size_t> order;
  const auto cheapest = [&](std::size_t v, bool outgoing) {
    order.clear();
    for (std::size_t u = 0; u < n; ++u) {
      const std::size_t a = outgoing ? v * n + u : u * n + v;
      if (u != v && candidate[a]) order.push_back(a);
    }
    const std::size_t k = std::min(per_node, order.size());
    std::partial_sort(
        order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), order.end(),
        [&](std::size_t a, std::size_t b) { return cost[a] < cost[b] || (cost[a] == cost[b] && a < b); });
    for (std::size_t t = 0; t < k; ++t) keep[order[t]] = 1;
  };
  for (std::size_t v = 0; v < n; ++v) {
    cheapest(v, true);
    cheapest(v, false);
  }
  return keep;
}

std::vector<std::size_t> arcsToPrice(const std::vector<double>& reduced_cost,
                                     const std::vector<char>& allowed, double tolerance, std::size_t cap) {
  std::vector<std::size_t> out;
  for (std::size_t a = 0; a < allowed.size(); ++a)
    if (allowed[a] && reduced_cost[a] > tolerance) out.push_back(a);
  if (out.size() > cap) {
    std::partial_sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(cap), out.end(),
                      [&](std::size_t a, std::size_t b) {
                        return reduced_cost[a] > reduced_cost[b] ||
                               (reduced_cost[a] == reduced_cost[b] && a < b);
                      });
    out.resize(cap);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace pdm
