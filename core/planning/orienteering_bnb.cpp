// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/orienteering_bnb.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <utility>

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kRootRounds = 4;  // the root's cut loop may run this many times longer than a node's

struct Node {
  double bound;  // the parent's (rounded) bound: the most this node can be worth
  OrienteeringLp::Query query;
  // Bit s: the branching decisions that led here are invariant under symmetry s (reduced-cost fixing does
  // not count: it closes only what cannot beat the incumbent, which an image cannot either).
  unsigned symmetric = 0;
  std::shared_ptr<const OrienteeringLp::Basis> basis;  // the parent's final one (speed only)
};

using Symmetry = OrienteeringBranchAndBound::Symmetry;

// The image of arc (i, j): (sigma i, sigma j), or (sigma j, sigma i) for a reversal.
std::pair<std::size_t, std::size_t> image(const Symmetry& g, std::size_t i, std::size_t j) {
  return g.reversed ? std::make_pair(g.sigma[j], g.sigma[i]) : std::make_pair(g.sigma[i], g.sigma[j]);
}

// Whether the symmetry maps the root query onto itself: the start fixed (a reversal: swapped with the end),
// the same nodes open and forced, the same arcs fixed.
bool invariant(const OrienteeringLp::Query& q, const Symmetry& g, std::size_t end) {
  const std::size_t n = g.sigma.size();
  if (n == 0 || q.start >= n || end >= n) return false;
  const bool ends_kept = g.reversed ? g.sigma[q.start] == end && g.sigma[end] == q.start
                                    : g.sigma[q.start] == q.start && g.sigma[end] == end;
  if (!ends_kept) return false;
  const auto flag = [](const std::vector<char>& v, std::size_t i) { return i < v.size() && v[i] != 0; };
  for (std::size_t i = 0; i < n; ++i)
    if (flag(q.open, i) != flag(q.open, g.sigma[i]) || flag(q.forced, i) != flag(q.forced, g.sigma[i]))
      return false;
  using Arcs = std::vector<std::pair<std::size_t, std::size_t>>;
  const auto closed = [&](const Arcs& arcs) {
    for (const auto& [i, j] : arcs)
      if (i >= n || j >= n || std::find(arcs.begin(), arcs.end(), image(g, i, j)) == arcs.end()) return false;
    return true;
  };
  return closed(q.arcs_off) && closed(q.arcs_on);
}

// The least bound that still beats `incumbent` once rounded down (every bound below it prunes): a node's cut
// loop may stop there rather than at the incumbent itself. Found by bisection on `round_down` (monotone);
// the incumbent itself when nothing above it rounds down to it.
double pruneBelow(double incumbent, const std::function<double(double)>& round_down) {
  if (!std::isfinite(incumbent)) return incumbent;
  double lo = incumbent, hi = incumbent + std::max(1.0, std::abs(incumbent));
  for (int k = 0; k < 60 && !(round_down(hi) > incumbent); ++k) hi = incumbent + 2.0 * (hi - incumbent);
  if (!(round_down(hi) > incumbent)) return incumbent;
  for (int k = 0; k < 60; ++k) {  // invariant: round_down(lo) <= incumbent < round_down(hi)
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    (round_down(mid) > incumbent ? hi : lo) = mid;
  }
  return lo;
}

struct ByBound {
  bool operator()(const Node& a, const Node& b) const { return a.bound < b.bound; }
};

// Reduced-cost fixing: a node or an arc every path through which is bounded by no more than the incumbent
// cannot be on a path that matters in this subtree; closing it keeps every bound of the subtree admissible
// for the paths that beat the incumbent, and makes the later relaxations tighter.
void fixByReducedCost(const OrienteeringLp::Result& r, double incumbent,
                      const std::function<double(double)>& round_down, OrienteeringLp::Query& q) {
  const std::size_t n = r.node_in.size();
  if (n == 0 || r.arc_in.size() != n * n) return;
  q.open.resize(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (q.open[i] && !(i < q.forced.size() && q.forced[i]) && !(round_down(r.node_in[i]) > incumbent))
      q.open[i] = 0;
  if (r.node_out.size() == n) {  // and forcing in the nodes that every path that matters visits
    q.forced.resize(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      if (q.open[i] && !q.forced[i] && !(round_down(r.node_out[i]) > incumbent)) q.forced[i] = 1;
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j && !(round_down(r.arc_in[i * n + j]) > incumbent)) q.arcs_off.emplace_back(i, j);
}

// The arcs the root's fixing closed for the whole search, n x n: those it fixed to 0 and those of
// the nodes it closed.
std::vector<char> closedArcs(const OrienteeringLp::Query& q, std::size_t n, std::size_t end) {
  std::vector<char> drop(n * n, 0);
  for (const auto& [i, j] : q.arcs_off) drop[i * n + j] = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const bool kept =
        i == q.start || i == end || (i < q.open.size() && q.open[i]) || (i < q.forced.size() && q.forced[i]);
    if (kept) continue;
    for (std::size_t j = 0; j < n; ++j) drop[i * n + j] = drop[j * n + i] = 1;
  }
  return drop;
}

// The two children of branching on node i: out and in; on an orbit where the node is invariant under some
// symmetries: i in (invariant under those that fix i), or i and all its images out (invariant under those
// that map that set onto itself).
std::pair<Node, Node> splitOnNode(const Node& base, std::size_t i, std::size_t n,
                                  const std::vector<Symmetry>& symmetries) {
  std::pair<Node, Node> c{base, base};
  auto& [left, right] = c;
  left.query.open.resize(n, 0);
  right.query.forced.resize(n, 0);
  right.query.forced[i] = 1;
  std::vector<char> out(n, 0);
  out[i] = 1;
  for (std::size_t s = 0; s < symmetries.size(); ++s)
    if (base.symmetric >> s & 1) out[symmetries[s].sigma[i]] = 1;
  for (std::size_t v = 0; v < n; ++v)
    if (out[v]) left.query.open[v] = 0;
  for (std::size_t s = 0; s < symmetries.size(); ++s) {
    if (!(base.symmetric >> s & 1)) continue;
    const std::vector<std::size_t>& sigma = symmetries[s].sigma;
    if (sigma[i] != i) right.symmetric &= ~(1u << s);
    for (std::size_t v = 0; v < n; ++v)
      if (out[v] && !out[sigma[v]]) left.symmetric &= ~(1u << s);
  }
  return c;
}

// The two children of branching on an arc: off (with its images where the node is invariant: the image of
// a path that flies an image flies the arc itself), and on. The first keeps no symmetry (the simple, safe
// side), the second those that map the arc onto itself.
std::pair<Node, Node> splitOnArc(const Node& base, std::pair<std::size_t, std::size_t> arc,
                                 const std::vector<Symmetry>& symmetries) {
  std::pair<Node, Node> c{base, base};
  auto& [left, right] = c;
  left.query.arcs_off.push_back(arc);
  right.query.arcs_on.push_back(arc);
  left.symmetric = 0;
  for (std::size_t s = 0; s < symmetries.size(); ++s) {
    if (!(base.symmetric >> s & 1)) continue;
    const auto mapped = image(symmetries[s], arc.first, arc.second);
    if (mapped == arc) continue;
    left.query.arcs_off.push_back(mapped);
    right.symmetric &= ~(1u << s);
  }
  return c;
}

}  // namespace

OrienteeringBranchAndBound::Answer OrienteeringBranchAndBound::solve(
    const OrienteeringLp::Query& root_query, double floor, long node_limit,
    const std::function<double(double)>& round_down) {
  Answer answer;
  double incumbent = floor;  // paths worth at most this do not matter
  std::priority_queue<Node, std::vector<Node>, ByBound> open;
  unsigned root_symmetric = 0;
  for (std::size_t s = 0; s < symmetries_.size() && s < 32; ++s)
    if (invariant(root_query, symmetries_[s], lp_.end())) {
      root_symmetric |= 1u << s;
      ++answer.symmetries;
    }
  open.push({kInf, root_query, root_symmetric, nullptr});
  bool first = true;
  OrienteeringLp* lp = &lp_;  // the LP of the search: the borrowed one, or a smaller copy of it
  std::unique_ptr<OrienteeringLp> owned;
  const auto stopped = [&] { return root_query.stop_requested && root_query.stop_requested(); };
  while (!open.empty() && answer.nodes < node_limit && !(answer.nodes > 0 && stopped())) {
    Node node = open.top();
    open.pop();
    if (!(node.bound > incumbent)) continue;  // best first: every open node is worth at most this
    OrienteeringLp::Query q = node.query;
    q.warm_start = node.basis;
    // The cut loop may stop once the node cannot beat the incumbent.
    q.cutoff = pruneBelow(incumbent, round_down);
    if (first) {  // the root's cuts serve every node, and its bound fixes arcs for the whole search
      q.max_rounds = root_rounds_ > 0 ? root_rounds_ : q.max_rounds * kRootRounds;
      q.tailing = 0.0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    OrienteeringLp::Result r = lp->solve(q);
    ++answer.nodes;
    if (first) {
      answer.root_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      answer.root = r;
      first = false;
    }
    if (!r.solved) {  // no answer from the solver: this node keeps its parent's bound, unexplored
      open.push(node);
      break;
    }
    if (!r.feasible) continue;
    // A loop cut short (tailing off, the cutoff) may end above its parent's bound: both hold, keep the lower.
    const double bound = std::min(node.bound, round_down(r.bound));
    if (!(bound > incumbent)) continue;
    if (r.integral) {  // a path: its reward is the relaxation's value
      incumbent = std::max(incumbent, round_down(r.bound));
      continue;
    }
    Node base{bound, node.query, node.symmetric, nullptr};
    fixByReducedCost(r, incumbent, round_down, base.query);
    if (answer.nodes == 1 && r.y.size() > 0) {
      // The root's fixing holds for the whole search: without those arcs every later LP is smaller.
      const std::vector<char> drop = closedArcs(base.query, r.y.size(), lp_.end());
      std::size_t dropped = 0;
      for (char d : drop) dropped += d ? 1 : 0;
      if (4 * dropped >= drop.size()) {
        owned = lp_.without(drop);
        lp = owned.get();
      }
    }
    base.basis = lp->basis();  // after the switch to the copy, the root's basis is of no use to it
    std::pair<Node, Node> children = r.branch_node < r.y.size()
                                         ? splitOnNode(base, r.branch_node, r.y.size(), symmetries_)
                                         : splitOnArc(base, r.branch_arc, symmetries_);
    for (Node* child : {&children.second, &children.first})
      if (child->bound > incumbent) open.push(std::move(*child));
  }
  double rest = -kInf;
  while (!open.empty()) {
    rest = std::max(rest, open.top().bound);
    open.pop();
  }
  answer.complete = !(rest > incumbent);
  answer.bound = std::max(incumbent, rest);
  return answer;
}

}  // namespace pdm
