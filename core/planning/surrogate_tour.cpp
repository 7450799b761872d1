// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/surrogate_tour.h"

#include <algorithm>
#include <limits>

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

SurrogateTour::SurrogateTour(const SurrogateGraph& graph) : graph_(&graph) {
  const std::size_t nodes = graph_->size() + 1;
  pos_.assign(nodes, 0);
  prev_.assign(nodes, nodes);
  next_.assign(nodes, nodes);
  dirty_.assign(nodes, 0);
  refresh();
}

void SurrogateTour::set(std::vector<std::size_t> body) {
  const std::size_t none = graph_->size() + 1;
  for (std::size_t v : body_) {
    pos_[v] = 0;
    prev_[v] = next_[v] = none;  // off the route: a node put back is looked at again
  }
  body_ = std::move(body);
  refresh();
}

void SurrogateTour::refresh() {
  const std::size_t m = body_.size();
  fwd_.assign(m + 2, 0.0);
  rev_.assign(m + 2, 0.0);
  reward_ = 0.0;
  for (std::size_t k = 0; k <= m; ++k) {
    fwd_[k + 1] = fwd_[k] + c(at(k), at(k + 1));
    rev_[k + 1] = k >= 1 ? rev_[k] + c(at(k + 1), at(k)) : 0.0;
  }
  for (std::size_t k = 0; k < m; ++k) {
    pos_[body_[k]] = static_cast<long>(k + 1);
    reward_ += graph_->reward(body_[k]);
  }
  // A node whose neighbours on the route changed is looked at again by improve().
  const std::size_t none = graph_->size() + 1;
  for (std::size_t k = 0; k <= m; ++k) {
    const std::size_t v = at(k);
    const std::size_t before = k == 0 ? none : at(k - 1), after = at(k + 1);
    if (prev_[v] != before || next_[v] != after) {
      prev_[v] = before;
      next_[v] = after;
      if (!dirty_[v]) {
        dirty_[v] = 1;
        dirty_list_.push_back(v);
      }
    }
  }
}

SurrogateTour::Insertion SurrogateTour::cheapestInsertion(std::size_t node) const {
  Insertion best{0, kInf};
  for (std::size_t k = 0; k <= body_.size(); ++k) {
    const std::size_t a = at(k), b = at(k + 1);
    const double d = c(a, node) + c(node, b) - c(a, b);
    if (d < best.delta) best = {k, d};
  }
  return best;
}

SurrogateTour::Insertion SurrogateTour::nearInsertion(std::size_t node) const {
  const std::size_t m = body_.size();
  Insertion best{0, kInf};
  auto edge = [&](std::size_t k) {  // the edge (k, k + 1) of the sequence
    const std::size_t a = at(k), b = at(k + 1);
    const double d = c(a, node) + c(node, b) - c(a, b);
    if (d < best.delta) best = {k, d};
  };
  bool any = false;
  for (std::size_t nb : graph_->neighbours(node)) {
    const long p = pos_[nb];
    if (p < 1) continue;
    any = true;
    edge(static_cast<std::size_t>(p) - 1);
    edge(static_cast<std::size_t>(p));
  }
  // Far from every node of a long route: not worth a scan (the destroys reach such regions another way).
  if (!any && m > 2 * graph_->neighbours(node).size()) return {0, kInf};
  if (!any) return cheapestInsertion(node);
  edge(0);
  edge(m);
  return best;
}

void SurrogateTour::insert(std::size_t node, std::size_t before) {
  std::vector<std::size_t> next = body_;
  next.insert(next.begin() + static_cast<long>(before), node);
  set(std::move(next));
}

double SurrogateTour::removalSaving(std::size_t index) const {
  const std::size_t k = index + 1;
  return c(at(k - 1), at(k)) + c(at(k), at(k + 1)) - c(at(k - 1), at(k + 1));
}

void SurrogateTour::removeAt(std::size_t index) {
  std::vector<std::size_t> next = body_;
  next.erase(next.begin() + static_cast<long>(index));
  set(std::move(next));
}

void SurrogateTour::reverse(std::size_t from, std::size_t to) {
  std::reverse(body_.begin() + static_cast<long>(from - 1), body_.begin() + static_cast<long>(to));
  refresh();
}

// Moves the segment at sequence positions i .. i+len-1 to follow position `after` (outside it), reversed
// or not.
void SurrogateTour::moveSegment(std::size_t i, std::size_t len, std::size_t after, bool reversed) {
  std::vector<std::size_t> seg(body_.begin() + static_cast<long>(i - 1),
                               body_.begin() + static_cast<long>(i - 1 + len));
  if (reversed) std::reverse(seg.begin(), seg.end());
  std::vector<std::size_t> next;
  next.reserve(body_.size());
  for (std::size_t k = 0; k <= body_.size(); ++k) {
    if (k >= 1 && !(k >= i && k < i + len)) next.push_back(body_[k - 1]);
    if (k == after) next.insert(next.end(), seg.begin(), seg.end());
  }
  set(std::move(next));
}

bool SurrogateTour::tryReverse(std::size_t i, std::size_t j) {
  if (i < 1 || j > body_.size() || i >= j) return false;
  // Edges (i-1, i) and (j, j+1) become (i-1, j) and (i, j+1); the inside runs backwards.
  const double delta = c(at(i - 1), at(j)) + c(at(i), at(j + 1)) - c(at(i - 1), at(i)) - c(at(j), at(j + 1)) +
                       (rev_[j] - rev_[i]) - (fwd_[j] - fwd_[i]);
  if (delta < -1e-9 * std::max(1.0, fwd_.back())) {
    reverse(i, j);
    return true;
  }
  return false;
}

// 2-opt: a new edge between node a (at sequence position p) and a near neighbour c (at q), in each of the
// four ways a reversal can make it.
bool SurrogateTour::twoOpt(std::size_t a) {
  const long pa = a == graph_->start() ? 0 : pos_[a];
  if (a != graph_->start() && pa < 1) return false;
  const auto p = static_cast<std::size_t>(pa);
  for (std::size_t nb : graph_->neighbours(a)) {
    const long qc = pos_[nb];
    if (qc < 1) continue;
    const auto q = static_cast<std::size_t>(qc);
    if (q > p) {
      if (tryReverse(p + 1, q)) return true;            // (a, c) and (next a, next c)
      if (p >= 1 && tryReverse(p, q - 1)) return true;  // (prev a, prev c) and (a, c)
    } else if (q < p) {
      if (tryReverse(q + 1, p)) return true;  // (c, a) and (next c, next a)
      if (tryReverse(q, p - 1)) return true;  // (prev c, prev a) and (c, a)
    }
  }
  return false;
}

// Moves the segment at sequence positions i .. i+len-1 next to a near neighbour of its first or last node,
// either way round, if that is cheaper.
bool SurrogateTour::trySegment(std::size_t i, std::size_t len) {
  const std::size_t m = body_.size();
  if (i < 1 || i + len - 1 > m) return false;
  const double tol = 1e-9 * std::max(1.0, fwd_.back());
  const std::size_t s0 = at(i), sl = at(i + len - 1), pr = at(i - 1), nx = at(i + len);
  const double removed = c(pr, s0) + c(sl, nx) - c(pr, nx);
  const double inner_fwd = fwd_[i + len - 1] - fwd_[i];
  const double inner_rev = rev_[i + len - 1] - rev_[i];
  for (const std::size_t end_node : {s0, sl}) {
    for (std::size_t nb : graph_->neighbours(end_node)) {
      const long npos = pos_[nb];
      if (npos < 1) continue;
      const auto j = static_cast<std::size_t>(npos);
      for (const std::size_t after : {j - 1, j}) {             // the edges on both sides of the neighbour
        if (after + 1 >= i && after <= i + len - 1) continue;  // touches the segment
        const std::size_t x = at(after), y = at(after + 1);
        const double base = c(x, y);
        const double forward = c(x, s0) + c(sl, y) - base;
        const double backward = c(x, sl) + c(s0, y) - base + inner_rev - inner_fwd;
        if (std::min(forward, backward) - removed < -tol) {
          moveSegment(i, len, after, backward < forward);
          return true;
        }
      }
    }
  }
  return false;
}

// Or-opt: the segments of one to three nodes that begin or end at node a.
bool SurrogateTour::orOpt(std::size_t a) {
  const long pa = pos_[a];
  if (pa < 1) return false;
  const auto p = static_cast<std::size_t>(pa);
  for (std::size_t len = 1; len <= 3; ++len) {
    if (trySegment(p, len)) return true;
    if (len > 1 && p + 1 >= len && trySegment(p + 1 - len, len)) return true;
  }
  return false;
}

void SurrogateTour::doubleBridge(std::size_t i, std::size_t j, std::size_t k) {
  std::vector<std::size_t> next;
  next.reserve(body_.size());
  next.insert(next.end(), body_.begin(), body_.begin() + static_cast<long>(i));
  next.insert(next.end(), body_.begin() + static_cast<long>(j), body_.begin() + static_cast<long>(k));
  next.insert(next.end(), body_.begin() + static_cast<long>(i), body_.begin() + static_cast<long>(j));
  next.insert(next.end(), body_.begin() + static_cast<long>(k), body_.end());
  set(std::move(next));
}

double SurrogateTour::improve(int max_moves) {
  const double before = cost();
  int moves = 0;
  while (!dirty_list_.empty() && moves < max_moves) {
    const std::size_t a = dirty_list_.back();
    dirty_list_.pop_back();
    if (!dirty_[a]) continue;
    if (twoOpt(a) || orOpt(a)) {  // refresh() marked the nodes whose edges changed, a among them
      ++moves;
      continue;
    }
    dirty_[a] = 0;
  }
  return before - cost();
}

}  // namespace pdm
