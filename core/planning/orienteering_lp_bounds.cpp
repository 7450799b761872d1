// SPDX-License-Identifier: GPL-3.0-or-later
// The bounds of the orienteering LP from a set of row multipliers (planning/orienteering_lp.h): weak duality
// over every flyable arc, those priced out of the LP included (an absent arc is a column held at 0, so its
// box [0, 1] counts like any column's), and the reduced-cost fixing bounds. No CLP here: only multipliers.
#include <algorithm>
#include <cmath>

#include "planning/orienteering_lp_impl.h"
#include "planning/orienteering_pricing.h"

namespace pdm {

using orienteering_lp_detail::kInf;
using orienteering_lp_detail::withSlack;

bool OrienteeringLp::Impl::valid(const Cut& cut, const Query& q) const {
  const bool start_inside = q.start < cut.member.size() && cut.member[q.start] != 0;
  switch (cut.kind) {
    case Cut::Inner:
      return q.start != end || !start_inside;
    case Cut::Into:
      return !start_inside;
    case Cut::Cover:
      if (cut.least_from != q.start) {
        cut.least.clear();
        for (std::size_t r = 0; r < resources.size(); ++r)
          cut.least.push_back(leastCostThrough(shortest[r], n, q.start, end, cut.nodes));
        cut.least_from = q.start;
      }
      for (std::size_t r = 0; r < resources.size(); ++r) {
        const double cap = capacity(q, r);
        if (std::isfinite(cap) && cut.least[r] > withSlack(cap)) return true;
      }
      return false;
    case Cut::Rounded:
      return q.start == cut.start && capacity(q, cut.resource) <= cut.capacity;
    case Cut::Place:
      return true;
  }
  return false;
}

std::vector<signed char> OrienteeringLp::Impl::arcBoxes(const Query& q) const {
  std::vector<signed char> box;
  if (q.arcs_off.empty() && q.arcs_on.empty()) return box;
  box.assign(n * n, -1);
  for (const auto& [i, j] : q.arcs_off) box[i * n + j] = 0;
  for (const auto& [i, j] : q.arcs_on) box[i * n + j] = 1;
  return box;
}

std::vector<char> OrienteeringLp::Impl::absentForQuery(const Query& q) const {
  std::vector<char> allowed(n * n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (column[i * n + j] < 0 && onSomePath(q, i, j)) allowed[i * n + j] = 1;
  for (const auto& [i, j] : q.arcs_off) allowed[i * n + j] = 0;  // closed in this subtree: never back
  return allowed;
}

std::vector<double> OrienteeringLp::Impl::absentArcReducedCosts(const Multipliers& m) const {
  ArcDuals duals;
  for (std::size_t i = 0; i < n; ++i) {
    duals.out.push_back(m.pi[static_cast<std::size_t>(outRow(i))]);
    duals.in.push_back(m.pi[static_cast<std::size_t>(inRow(i))]);
  }
  std::vector<const std::vector<double>*> costs;
  for (std::size_t r = 0; r < resources.size(); ++r) {
    duals.resource.push_back(m.pi[static_cast<std::size_t>(resourceRow(r))]);
    costs.push_back(&resources[r].arc_cost);
  }
  for (std::size_t c = 0; c < cuts.size(); ++c) {
    const double p = m.pi[static_cast<std::size_t>(cutRow(c))];
    if (p != 0.0 && (cuts[c].kind == Cut::Inner || cuts[c].kind == Cut::Into))  // the rows with arcs
      duals.cuts.push_back({&cuts[c].member, cuts[c].kind == Cut::Inner, p});
  }
  return arcReducedCosts(n, costs, candidate, duals);
}

// For any row multipliers pi: r.x = pi.Ax + d.x, so over the box of every row activity and column value,
// r.x <= sum_rows max(pi_r a_r) + sum_cols max(d_j x_j): an upper bound whatever pi is. The boxes are those
// every path of the query lies in: y fixed for the start, the end and forced nodes, 0 for closed ones; an arc
// 0 when it touches a closed node, enters the start, leaves the end or is fixed off, 1 when fixed on, else
// [0, 1].
OrienteeringLp::Result OrienteeringLp::Impl::evaluate(const Query& q, const Multipliers& m) const {
  const bool cycle = q.start == end;
  auto pi = [&](int row) {
    return static_cast<std::size_t>(row) < m.pi.size() ? m.pi[static_cast<std::size_t>(row)] : 0.0;
  };
  double bound = 0.0;
  if (!cycle) bound += -pi(inRow(q.start)) - pi(outRow(end));
  for (std::size_t r = 0; r < resources.size(); ++r) {
    const double p = pi(resourceRow(r));
    if (p == 0.0) continue;
    const double cap = capacity(q, r);
    if (!std::isfinite(cap)) return Result();  // a price on an unbounded row: no bound from these multipliers
    bound += p * withSlack(cap);
  }
  for (std::size_t c = 0; c < cuts.size(); ++c) {
    const double p = pi(cutRow(c));
    if (p == 0.0) continue;
    if (!valid(cuts[c], q)) return Result();  // a price on a row this query must leave out
    if (cuts[c].kind == Cut::Cover) bound += p * (static_cast<double>(cuts[c].nodes.size()) - 1.0);
    if (cuts[c].kind == Cut::Rounded) bound += p * cuts[c].rounded.rhs;
    if (cuts[c].kind == Cut::Place) bound += p;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double d = m.d[static_cast<std::size_t>(y(i))];
    if (forced(q, i))
      bound += d;
    else if (open(q, i))
      bound += std::max(0.0, d);
  }
  // Every flyable arc counts, with a column or not: an absent arc is a column the LP holds at 0.
  const std::vector<signed char> arc_box = arcBoxes(q);
  auto arcTerm = [&](std::size_t a) {
    const double d = m.arc_d[a];
    if (arc_box.empty() || arc_box[a] < 0) return std::max(0.0, d);
    return arc_box[a] == 1 ? d : 0.0;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (onSomePath(q, i, j)) bound += arcTerm(i * n + j);
  Result out;
  out.solved = true;
  // The start's reward is on every path and not the completion's; likewise the end's when it is counted.
  const double known = reward[q.start] + (!cycle && !q.count_end ? reward[end] : 0.0);
  out.bound = bound - known;
  out.first_arc.assign(n, -kInf);
  for (std::size_t j = 0; j < n; ++j) {
    if (j == q.start || !open(q, j)) continue;
    const std::size_t a = q.start * n + j;
    if (!candidate[a]) continue;
    if (!arc_box.empty() && arc_box[a] == 0) continue;
    out.first_arc[j] = out.bound - arcTerm(a) + m.arc_d[a];
  }
  for (std::size_t r = 0; r < resources.size(); ++r)
    out.capacity_price.push_back(std::max(0.0, pi(resourceRow(r))));
  return out;
}

void OrienteeringLp::Impl::addFixingBounds(const Query& q, const Multipliers& m, Result& out) const {
  const std::vector<signed char> box = arcBoxes(q);
  // A node or an arc whose box [0, 1] shrinks to {1}: its term max(0, d) becomes d.
  out.node_in.assign(n, kInf);
  out.node_out.assign(n, kInf);
  out.arc_in.assign(n * n, kInf);
  for (std::size_t i = 0; i < n; ++i) {
    if (forced(q, i) || !open(q, i)) continue;
    const double d = m.d[static_cast<std::size_t>(y(i))];
    out.node_in[i] = out.bound - std::max(0.0, d) + d;
    out.node_out[i] = out.bound - std::max(0.0, d);  // its box {0}: the term max(0, d) becomes 0
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t a = i * n + j;
      if (!onSomePath(q, i, j) || (!box.empty() && box[a] >= 0)) continue;  // fixed: its box is no [0, 1]
      out.arc_in[a] = out.bound - std::max(0.0, m.arc_d[a]) + m.arc_d[a];
    }
}

}  // namespace pdm
