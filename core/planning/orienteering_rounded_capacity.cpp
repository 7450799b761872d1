// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/orienteering_rounded_capacity.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdm {
namespace {

constexpr double kSupport = 1e-7;     // an arc value above this is in the LP solution's support
constexpr double kRounding = 1e-9;    // room for the rounding of a coefficient: each may exceed by this
constexpr std::size_t kLambdas = 24;  // divisors at most, from the support's costs (the cheapest first)
constexpr int kMaxLayers = 400;       // the walks' weight layers at most (each n x n arcs)
constexpr double kInf = std::numeric_limits<double>::infinity();

// The most weight a walk from the start to the end within the capacity collects, the weights whole and
// >= 0 (-1: an arc no path flies): by layers of weight, each the least cost to reach every node with exactly
// that weight (closed under the arcs of weight 0). A path is a walk, so no path collects more. -1 when the
// layers would pass `max_layers`.
double maxWalkWeight(std::size_t n, const std::vector<int>& weight, const std::vector<double>& cost,
                     std::size_t start, std::size_t end, double capacity, int max_layers) {
  std::vector<std::vector<double>> least(1, std::vector<double>(n, kInf));
  least[0][start] = 0.0;
  const auto close = [&](std::vector<double>& layer) {
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t a = 0; a < n * n; ++a)
        if (weight[a] == 0 && layer[a / n] + cost[a] < layer[a % n]) {
          layer[a % n] = layer[a / n] + cost[a];
          changed = true;
        }
    }
  };
  close(least[0]);
  double best = least[0][end] <= capacity ? 0.0 : -1.0;
  for (int w = 0; w < static_cast<int>(least.size()); ++w) {
    const std::vector<double> layer = least[static_cast<std::size_t>(w)];
    for (std::size_t a = 0; a < n * n; ++a) {
      if (weight[a] <= 0 || !(layer[a / n] + cost[a] <= capacity)) continue;
      const std::size_t to = static_cast<std::size_t>(w + weight[a]);
      if (to > static_cast<std::size_t>(max_layers)) return -1.0;
      if (least.size() <= to) least.resize(to + 1, std::vector<double>(n, kInf));
      least[to][a % n] = std::min(least[to][a % n], layer[a / n] + cost[a]);
    }
    if (w + 1 < static_cast<int>(least.size())) close(least[static_cast<std::size_t>(w + 1)]);
    if (least[static_cast<std::size_t>(w)][end] <= capacity) best = w;
  }
  return best;
}

// Weighted counts of the arcs (phi = 0): sum_a w_a x_a <= the most weight a walk within the capacity
// collects, for w = 1 (the number of arcs) and w = floor(c_a / v) for the support's costs v; this is the
// Chvatal-Gomory rounding of the capacity row lifted by the walks' structure (parity included).
void walkCounts(std::size_t n, const std::vector<double>& x, const std::vector<char>& in_lp,
                const std::vector<double>& cost, const std::vector<double>& shortest, std::size_t start,
                std::size_t end, double capacity, double tolerance, RoundedCapacityMemo* memo,
                std::vector<std::pair<double, RoundedCapacityCut>>& found) {
  const bool cycle = start == end;
  const auto usable = [&](std::size_t a) {
    const std::size_t i = a / n, j = a % n;
    return i != j && in_lp[a] && std::isfinite(cost[a]) && (cycle || (j != start && i != end)) &&
           shortest[start * n + i] + cost[a] + shortest[j * n + end] <= capacity;
  };
  std::vector<double> divisors{0.0};  // 0: every arc weighs 1
  for (std::size_t a = 0; a < n * n; ++a)
    if (x[a] > kSupport && usable(a)) divisors.push_back(cost[a]);
  std::sort(divisors.begin() + 1, divisors.end());
  divisors.erase(std::unique(divisors.begin(), divisors.end(),
                             [](double p, double q) { return q - p <= 1e-9 * std::max(1.0, q); }),
                 divisors.end());
  if (divisors.size() > kLambdas) divisors.resize(kLambdas);
  for (double v : divisors) {
    if (v != 0.0 && capacity / v > kMaxLayers) continue;
    std::vector<int> weight(n * n, -1);
    RoundedCapacityCut cut;
    double lhs = 0.0;
    for (std::size_t a = 0; a < n * n; ++a) {
      if (!usable(a)) continue;
      // floor(c_a / v) rounded down past any rounding of the division: a smaller weight stays valid.
      weight[a] = v == 0.0 ? 1 : static_cast<int>(std::floor(cost[a] / v * (1.0 - 1e-12)));
      if (weight[a] == 0) continue;
      cut.terms.emplace_back(a, static_cast<double>(weight[a]));
      lhs += weight[a] * x[a];
    }
    const auto key = std::make_tuple(start, capacity, v);
    const auto known = memo ? memo->walk_rhs.find(key) : decltype(memo->walk_rhs.end())();
    if (memo && known != memo->walk_rhs.end()) {
      cut.rhs = known->second;
    } else {
      cut.rhs = maxWalkWeight(n, weight, cost, start, end, capacity, kMaxLayers);
      if (memo) memo->walk_rhs.emplace(key, cut.rhs);
    }
    if (cut.rhs >= 0.0 && lhs - cut.rhs > tolerance) found.emplace_back(lhs - cut.rhs, std::move(cut));
  }
}

}  // namespace

std::vector<RoundedCapacityCut> separateRoundedCapacity(
    std::size_t n, const std::vector<double>& x, const std::vector<char>& in_lp,
    const std::vector<double>& cost, const std::vector<double>& shortest, std::size_t start, std::size_t end,
    double capacity, double tolerance, std::size_t limit, RoundedCapacityMemo* memo) {
  std::vector<std::pair<double, RoundedCapacityCut>> found;
  if (!std::isfinite(capacity) || !std::isfinite(shortest[start * n + end])) return {};
  walkCounts(n, x, in_lp, cost, shortest, start, end, capacity, tolerance, memo, found);
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& p, const auto& q) { return p.first > q.first; });
  if (found.size() > limit) found.resize(limit);
  std::vector<RoundedCapacityCut> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

}  // namespace pdm
