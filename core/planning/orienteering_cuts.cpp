// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/orienteering_cuts.h"

#include <algorithm>
#include <deque>
#include <limits>

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSupport = 1e-7;  // an arc value above this carries flow

}  // namespace

std::vector<SubtourSet> separateSubtours(std::size_t n, const std::vector<double>& x,
                                         const std::vector<double>& y, std::size_t start,
                                         const std::vector<char>& alive, double tolerance) {
  std::vector<std::vector<std::size_t>> adjacent(n);
  std::vector<double> capacity(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j || x[i * n + j] <= kSupport) continue;
      capacity[i * n + j] = x[i * n + j];
      adjacent[i].push_back(j);
      adjacent[j].push_back(i);
    }
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < n; ++k)
    if (k != start && y[k] > tolerance) order.push_back(k);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return y[a] > y[b]; });
  std::vector<SubtourSet> found;
  std::vector<char> covered(n, 0), seen(n);
  std::vector<std::size_t> parent(n);
  std::vector<double> residual;
  for (std::size_t k : order) {
    if (covered[k]) continue;
    residual = capacity;
    double flow = 0.0;
    for (;;) {  // Edmonds-Karp: shortest augmenting paths, until y_k is reached or no path is left
      std::fill(seen.begin(), seen.end(), 0);
      std::deque<std::size_t> queue{start};
      seen[start] = 1;
      while (!queue.empty() && !seen[k]) {
        const std::size_t u = queue.front();
        queue.pop_front();
        for (std::size_t v : adjacent[u])
          if (!seen[v] && residual[u * n + v] > kSupport) {
            seen[v] = 1;
            parent[v] = u;
            queue.push_back(v);
          }
      }
      if (!seen[k] || flow >= y[k]) break;
      double push = kInf;
      for (std::size_t v = k; v != start; v = parent[v]) push = std::min(push, residual[parent[v] * n + v]);
      for (std::size_t v = k; v != start; v = parent[v]) {
        residual[parent[v] * n + v] -= push;
        residual[v * n + parent[v]] += push;
      }
      flow += push;
    }
    if (flow >= y[k] - tolerance) continue;
    SubtourSet s;
    s.k = k;
    s.member.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) s.member[i] = !seen[i] && (alive[i] || i == k) ? 1 : 0;
    for (std::size_t i = 0; i < n; ++i)
      if (s.member[i] && y[i] <= y[k]) covered[i] = 1;
    found.push_back(std::move(s));
  }
  return found;
}

double leastCostThrough(const std::vector<double>& sp, std::size_t n, std::size_t start, std::size_t end,
                        const std::vector<std::size_t>& nodes) {
  // Pairs and triples (the covers' sizes, asked for every candidate of every round) without allocating;
  // the sums in the order of the general case below, so the same value to the last bit.
  const auto through = [&](const std::size_t* o, std::size_t k) {
    double c = sp[start * n + o[0]];
    for (std::size_t t = 0; t + 1 < k; ++t) c += sp[o[t] * n + o[t + 1]];
    return c + sp[o[k - 1] * n + end];
  };
  if (nodes.size() == 2 || nodes.size() == 3) {
    std::size_t o[3] = {nodes[0], nodes[1], nodes.size() == 3 ? nodes[2] : 0};
    const std::size_t k = nodes.size();
    // Sorted by hand (std::sort on a 3-element array trips GCC's array-bounds warning).
    if (o[0] > o[1]) std::swap(o[0], o[1]);
    if (k == 3 && o[1] > o[2]) std::swap(o[1], o[2]);
    if (k == 3 && o[0] > o[1]) std::swap(o[0], o[1]);
    double best = kInf;
    do best = std::min(best, through(o, k));
    while (std::next_permutation(o, o + k));
    return best;
  }
  std::vector<std::size_t> order(nodes);
  std::sort(order.begin(), order.end());
  double best = kInf;
  do {
    best = std::min(best, through(order.data(), order.size()));
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

std::vector<std::vector<std::size_t>> separateCovers(std::size_t n, const std::vector<double>& y,
                                                     std::size_t start, std::size_t end,
                                                     const std::vector<std::vector<double>>& shortest,
                                                     const std::vector<double>& capacity, double tolerance,
                                                     std::size_t limit) {
  std::vector<std::size_t> support;
  for (std::size_t i = 0; i < n; ++i)
    if (i != start && i != end && y[i] > tolerance) support.push_back(i);
  auto cover = [&](const std::vector<std::size_t>& nodes) {
    for (std::size_t r = 0; r < shortest.size() && r < capacity.size(); ++r)
      if (leastCostThrough(shortest[r], n, start, end, nodes) > capacity[r]) return true;
    return false;
  };
  std::vector<std::pair<double, std::vector<std::size_t>>> found;
  for (std::size_t a = 0; a < support.size(); ++a)
    for (std::size_t b = a + 1; b < support.size(); ++b) {
      const double excess = y[support[a]] + y[support[b]] - 1.0;
      if (excess > tolerance && cover({support[a], support[b]}))
        found.push_back({excess, {support[a], support[b]}});
    }
  if (found.empty()) {
    // Triples, the most candidates by far: per resource the cost of start -> u -> v and of v -> w -> end
    // over the support (m x m, by support index), so that an order of a triple is one sum.
    const std::size_t m = support.size();
    std::vector<std::vector<double>> head, tail;
    for (std::size_t r = 0; r < shortest.size() && r < capacity.size(); ++r) {
      const std::vector<double>& sp = shortest[r];
      head.emplace_back(m * m);
      tail.emplace_back(m * m);
      for (std::size_t u = 0; u < m; ++u)
        for (std::size_t v = 0; v < m; ++v) {
          const double uv = sp[support[u] * n + support[v]];
          head.back()[u * m + v] = sp[start * n + support[u]] + uv;
          tail.back()[u * m + v] = uv + sp[support[v] * n + end];
        }
    }
    const auto triple = [&](std::size_t a, std::size_t b, std::size_t c) {
      for (std::size_t r = 0; r < head.size(); ++r) {
        const std::vector<double>& h = head[r];
        const std::vector<double>& t = tail[r];
        const double least =
            std::min({h[a * m + b] + t[b * m + c], h[a * m + c] + t[c * m + b], h[b * m + a] + t[a * m + c],
                      h[b * m + c] + t[c * m + a], h[c * m + a] + t[a * m + b], h[c * m + b] + t[b * m + a]});
        if (least > capacity[r]) return true;
      }
      return false;
    };
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b)
        for (std::size_t c = b + 1; c < m; ++c) {
          const double excess = y[support[a]] + y[support[b]] + y[support[c]] - 2.0;
          if (excess > tolerance && triple(a, b, c))
            found.push_back({excess, {support[a], support[b], support[c]}});
        }
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& p, const auto& q) { return p.first > q.first; });
  if (found.size() > limit) found.resize(limit);
  std::vector<std::vector<std::size_t>> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

}  // namespace pdm
