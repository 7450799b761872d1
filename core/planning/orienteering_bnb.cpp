// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/orienteering_bnb.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <queue>

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kRootRounds = 4;  // the root's cut loop may run this many times longer than a node's

struct Node {
  double bound;  // the parent's (rounded) bound: the most this node can be worth
  OrienteeringLp::Query query;
};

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

}  // namespace

OrienteeringBranchAndBound::Answer OrienteeringBranchAndBound::solve(
    const OrienteeringLp::Query& root_query, double floor, long node_limit,
    const std::function<double(double)>& round_down) {
  Answer answer;
  double incumbent = floor;  // paths worth at most this do not matter
  std::priority_queue<Node, std::vector<Node>, ByBound> open;
  open.push({kInf, root_query});
  bool first = true;
  OrienteeringLp* lp = &lp_;  // the LP of the search: the borrowed one, or a smaller copy of it
  std::unique_ptr<OrienteeringLp> owned;
  const auto stopped = [&] { return root_query.stop_requested && root_query.stop_requested(); };
  while (!open.empty() && answer.nodes < node_limit && !(answer.nodes > 0 && stopped())) {
    Node node = open.top();
    open.pop();
    if (!(node.bound > incumbent)) continue;  // best first: every open node is worth at most this
    OrienteeringLp::Query q = node.query;
    q.cutoff = incumbent;  // the cut loop may stop once the node cannot beat the incumbent
    if (first) {           // the root's cuts serve every node, and its bound fixes arcs for the whole search
      q.max_rounds *= kRootRounds;
      q.tailing = 0.0;
    }
    OrienteeringLp::Result r = lp->solve(q);
    ++answer.nodes;
    if (first) {
      answer.root = r;
      first = false;
    }
    if (!r.solved) {  // no answer from the solver: this node keeps its parent's bound, unexplored
      open.push({node.bound, node.query});
      break;
    }
    if (!r.feasible) continue;
    const double bound = round_down(r.bound);
    if (!(bound > incumbent)) continue;
    if (r.integral) {  // a path: its reward is the relaxation's value
      incumbent = std::max(incumbent, round_down(r.bound));
      continue;
    }
    Node left{bound, node.query}, right{bound, node.query};
    fixByReducedCost(r, incumbent, round_down, left.query);
    fixByReducedCost(r, incumbent, round_down, right.query);
    if (answer.nodes == 1 && r.y.size() > 0) {
      // The root's fixing holds for the whole search: without those arcs every later LP is smaller.
      const std::vector<char> drop = closedArcs(left.query, r.y.size(), lp_.end());
      std::size_t dropped = 0;
      for (char d : drop) dropped += d ? 1 : 0;
      if (4 * dropped >= drop.size()) {
        owned = lp_.without(drop);
        lp = owned.get();
      }
    }
    if (r.branch_node < r.y.size()) {
      const std::size_t i = r.branch_node;
      left.query.open.resize(r.y.size(), 0);
      left.query.open[i] = 0;  // out
      right.query.forced.resize(r.y.size(), 0);
      right.query.forced[i] = 1;  // in
    } else {
      left.query.arcs_off.push_back(r.branch_arc);
      right.query.arcs_on.push_back(r.branch_arc);
    }
    open.push(std::move(right));
    open.push(std::move(left));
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
