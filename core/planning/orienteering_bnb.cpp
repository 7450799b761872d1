// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/orienteering_bnb.h"

#include <algorithm>
#include <limits>
#include <queue>

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Node {
  double bound;  // the parent's (rounded) bound: the most this node can be worth
  OrienteeringLp::Query query;
};

struct ByBound {
  bool operator()(const Node& a, const Node& b) const { return a.bound < b.bound; }
};

}  // namespace

OrienteeringBranchAndBound::Answer OrienteeringBranchAndBound::solve(
    const OrienteeringLp::Query& root_query, double floor, long node_limit,
    const std::function<double(double)>& round_down) {
  Answer answer;
  double incumbent = floor;  // paths worth at most this do not matter
  std::priority_queue<Node, std::vector<Node>, ByBound> open;
  open.push({kInf, root_query});
  bool first = true;
  const auto stopped = [&] { return root_query.stop_requested && root_query.stop_requested(); };
  while (!open.empty() && answer.nodes < node_limit && !(answer.nodes > 0 && stopped())) {
    Node node = open.top();
    open.pop();
    if (!(node.bound > incumbent)) continue;  // best first: every open node is worth at most this
    OrienteeringLp::Query q = node.query;
    q.cutoff = incumbent;  // the cut loop may stop once the node cannot beat the incumbent
    OrienteeringLp::Result r = lp_.solve(q);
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
