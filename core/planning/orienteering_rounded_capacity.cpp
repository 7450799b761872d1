// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/orienteering_rounded_capacity.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdm {
namespace {

constexpr int kMaxLayers = 1000;  // arcs of a walk at most (each layer one pass over the n x n arcs)
constexpr double kInf = std::numeric_limits<double>::infinity();

// The most arcs a walk from the start to the end within the capacity has: by layers of arc counts, each the
// least cost to reach every node with exactly that many arcs. A path is a walk, so no path has more. -1
// when the layers would pass kMaxLayers (arcs of almost no cost: a walk could zigzag on them at will).
double mostArcsOfAWalk(std::size_t n, const std::vector<char>& usable, const std::vector<double>& cost,
                       std::size_t start, std::size_t end, double capacity) {
  std::vector<double> layer(n, kInf), next(n);
  layer[start] = 0.0;
  double most = start == end ? 0.0 : -1.0;
  for (int k = 1; k <= kMaxLayers; ++k) {
    std::fill(next.begin(), next.end(), kInf);
    bool any = false;
    for (std::size_t a = 0; a < n * n; ++a)
      if (usable[a] && layer[a / n] + cost[a] <= capacity && layer[a / n] + cost[a] < next[a % n]) {
        next[a % n] = layer[a / n] + cost[a];
        any = true;
      }
    if (!any) return most;
    if (next[end] <= capacity) most = k;
    layer.swap(next);
  }
  return -1.0;
}

}  // namespace

std::vector<RoundedCapacityCut> separateRoundedCapacity(
    std::size_t n, const std::vector<double>& x, const std::vector<char>& in_lp,
    const std::vector<double>& cost, const std::vector<double>& shortest, std::size_t start, std::size_t end,
    double capacity, double tolerance, std::size_t limit, RoundedCapacityMemo* memo) {
  std::vector<std::pair<double, RoundedCapacityCut>> found;
  if (!std::isfinite(capacity) || !std::isfinite(shortest[start * n + end])) return {};
  // The arcs some path within the capacity may fly (none into the start or out of the end of a path).
  const bool cycle = start == end;
  std::vector<char> usable(n * n, 0);
  RoundedCapacityCut cut;
  double lhs = 0.0;
  for (std::size_t a = 0; a < n * n; ++a) {
    const std::size_t i = a / n, j = a % n;
    usable[a] = i != j && in_lp[a] && std::isfinite(cost[a]) && (cycle || (j != start && i != end)) &&
                shortest[start * n + i] + cost[a] + shortest[j * n + end] <= capacity;
    if (!usable[a]) continue;
    cut.terms.emplace_back(a, 1.0);
    lhs += x[a];
  }
  const auto key = std::make_pair(start, capacity);
  const auto known = memo ? memo->most_arcs.find(key) : decltype(memo->most_arcs.end())();
  if (memo && known != memo->most_arcs.end()) {
    cut.rhs = known->second;
  } else {
    cut.rhs = mostArcsOfAWalk(n, usable, cost, start, end, capacity);
    if (memo) memo->most_arcs.emplace(key, cut.rhs);
  }
  if (cut.rhs >= 0.0 && lhs - cut.rhs > tolerance) found.emplace_back(lhs - cut.rhs, std::move(cut));
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& p, const auto& q) { return p.first > q.first; });
  if (found.size() > limit) found.resize(limit);
  std::vector<RoundedCapacityCut> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

}  // namespace pdm
