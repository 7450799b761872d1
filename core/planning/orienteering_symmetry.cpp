// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/orienteering_symmetry.h"

#include <algorithm>
#include <map>
#include <utility>

namespace pdm {
namespace {

// The backtracking state: sigma so far (n: unassigned) and the candidates of each node.
class MirrorSearch {
 public:
  MirrorSearch(const std::vector<double>& rewards, const std::vector<std::vector<double>>& costs,
               bool reversed, long limit)
      : n_(rewards.size()),
        costs_(costs),
        reversed_(reversed),
        limit_(limit),
        sigma_(rewards.size(), rewards.size()) {
    // A node's image has its reward and, per resource, the same multisets of costs out of it and into it
    // (into it and out of it, reversed).
    std::vector<std::vector<double>> signature(n_), image(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      signature[i].push_back(rewards[i]);
      for (const std::vector<double>& c : costs_) {
        std::vector<double> out(n_), in(n_);
        for (std::size_t j = 0; j < n_; ++j) {
          out[j] = c[i * n_ + j];
          in[j] = c[j * n_ + i];
        }
        std::sort(out.begin(), out.end());
        std::sort(in.begin(), in.end());
        signature[i].insert(signature[i].end(), out.begin(), out.end());
        signature[i].insert(signature[i].end(), in.begin(), in.end());
        image[i].insert(image[i].end(), (reversed ? in : out).begin(), (reversed ? in : out).end());
        image[i].insert(image[i].end(), (reversed ? out : in).begin(), (reversed ? out : in).end());
      }
      image[i].insert(image[i].begin(), rewards[i]);
    }
    // Matched through a map (comparing every pair would cost n^3 on large instances).
    std::map<std::vector<double>, std::vector<std::size_t>> by_signature;
    for (std::size_t i = 0; i < n_; ++i) by_signature[signature[i]].push_back(i);
    candidates_.resize(n_);
    for (std::size_t j = 0; j < n_; ++j) {
      const auto it = by_signature.find(image[j]);
      if (it == by_signature.end()) continue;
      for (std::size_t i : it->second) candidates_[i].push_back(j);
    }
    for (auto& c : candidates_) std::sort(c.begin(), c.end());
  }

  [[nodiscard]] const std::vector<std::size_t>& candidates(std::size_t i) const { return candidates_[i]; }
  [[nodiscard]] const std::vector<std::size_t>& sigma() const { return sigma_; }

  // Assigns i <-> j (both ways) when consistent with every assignment so far; false otherwise.
  bool assign(std::size_t i, std::size_t j) {
    if (sigma_[i] != n_ || sigma_[j] != n_) return sigma_[i] == j;
    for (std::size_t k = 0; k < n_; ++k) {
      if (sigma_[k] == n_) continue;
      if (!same(i, k, j, sigma_[k]) || !same(j, k, i, sigma_[k])) return false;
    }
    if (!same(i, j, j, i)) return false;
    sigma_[i] = j;
    sigma_[j] = i;
    return true;
  }
  void unassign(std::size_t i) {
    const std::size_t j = sigma_[i];
    sigma_[i] = n_;
    if (j < n_) sigma_[j] = n_;
  }
  // Completes sigma over the nodes from `from` on; false when it cannot (or the step budget is spent).
  bool complete(std::size_t from) {
    while (from < n_ && sigma_[from] != n_) ++from;
    if (from == n_) return true;
    for (std::size_t j : candidates_[from]) {
      if (--limit_ < 0) return false;
      if (!assign(from, j)) continue;
      if (complete(from + 1)) return true;
      unassign(from);
    }
    return false;
  }

 private:
  // Whether the arcs a <-> b and their images c <-> d (d <-> c, reversed) cost the same in every resource.
  [[nodiscard]] bool same(std::size_t a, std::size_t b, std::size_t c, std::size_t d) const {
    if (reversed_) std::swap(c, d);
    for (const std::vector<double>& cost : costs_)
      if (!(cost[a * n_ + b] == cost[c * n_ + d]) || !(cost[b * n_ + a] == cost[d * n_ + c])) {
        // Equal infinities compare equal; anything else (NaN included) breaks the symmetry.
        return false;
      }
    return true;
  }

  std::size_t n_;
  const std::vector<std::vector<double>>& costs_;
  bool reversed_;
  long limit_;
  std::vector<std::size_t> sigma_;
  std::vector<std::vector<std::size_t>> candidates_;
};

}  // namespace

std::vector<std::size_t> findMirrorSymmetry(const std::vector<double>& rewards,
                                            const std::vector<std::vector<double>>& costs, std::size_t start,
                                            std::size_t end, bool reversed, long step_limit) {
  const std::size_t n = rewards.size();
  if (n < 3 || end >= n || start >= n || costs.empty() || (reversed && start == end)) return {};
  for (const std::vector<double>& c : costs)
    if (c.size() != n * n) return {};
  MirrorSearch search(rewards, costs, reversed, step_limit);
  if (!(reversed ? search.assign(start, end) : search.assign(end, end) && search.assign(start, start)))
    return {};
  // The first node that moves: each candidate pair in turn, the rest completed by backtracking.
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b : search.candidates(a)) {
      if (b <= a || search.sigma()[a] != n || search.sigma()[b] != n) continue;
      if (search.assign(a, b)) {
        bool fixed = true;  // the free nodes before a stay (else a smaller a would have been found)
        for (std::size_t f = 0; f < a && fixed; ++f)
          if (search.sigma()[f] == n) fixed = search.assign(f, f);
        if (fixed && search.complete(0)) return search.sigma();
        for (std::size_t f = 0; f < n; ++f)
          if (f != start && f != end) search.unassign(f);
      }
    }
  return {};
}

std::vector<OrienteeringSymmetry> findSymmetries(const std::vector<double>& rewards,
                                                 const std::vector<std::vector<double>>& costs,
                                                 std::size_t start, std::size_t end) {
  std::vector<std::size_t> mirror = findMirrorSymmetry(rewards, costs, start, end, false);
  std::vector<std::size_t> reversal = findMirrorSymmetry(rewards, costs, start, end, true);
  std::vector<OrienteeringSymmetry> out;
  if (!mirror.empty() && !reversal.empty()) {
    std::vector<std::size_t> product(mirror.size());
    for (std::size_t i = 0; i < product.size(); ++i) product[i] = mirror[reversal[i]];
    bool involution = true;
    for (std::size_t i = 0; i < product.size(); ++i) involution = involution && product[product[i]] == i;
    if (involution) out.push_back({std::move(product), true});
  }
  if (!mirror.empty()) out.push_back({std::move(mirror), false});
  if (!reversal.empty()) out.push_back({std::move(reversal), true});
  return out;
}

}  // namespace pdm
