// SPDX-License-Identifier: GPL-3.0-or-later
// The rows of the orienteering LP's cut pool (planning/orienteering_lp.h): subtour elimination, cover and
// rounded capacity cuts (planning/orienteering_rounded_capacity.h, separated here on the LP solution). No
// CLP here: the rows are queued in the pending block, which orienteering_lp.cpp hands to the solver.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "planning/orienteering_lp_impl.h"

namespace pdm {
namespace {

constexpr double kRoundedViolation = 1e-4;   // a rounded cut violated by less is not added
constexpr std::size_t kRoundedPerRound = 1;  // per resource (its one cut: the count of arcs)
constexpr double kRowInfinity = std::numeric_limits<double>::max();  // CLP's COIN_DBL_MAX

}  // namespace

std::size_t OrienteeringLp::Impl::separateRounded(const Query& q, const std::vector<double>& arc_value) {
  std::vector<char> in_lp(n * n, 0);
  for (std::size_t a = 0; a < n * n; ++a) in_lp[a] = column[a] >= 0 ? 1 : 0;
  std::size_t added = 0;
  rounded_memo.resize(resources.size());
  for (std::size_t r = 0; r < resources.size(); ++r) {
    const double cap = capacity(q, r);
    if (!std::isfinite(cap)) continue;
    for (RoundedCapacityCut& cut : separateRoundedCapacity(
             n, arc_value, in_lp, resources[r].arc_cost, shortest[r], q.start, end,
             orienteering_lp_detail::withSlack(cap), kRoundedViolation, kRoundedPerRound, &rounded_memo[r])) {
      addRoundedCut(std::move(cut), q.start, r, cap);
      ++added;
    }
  }
  return added;
}

void OrienteeringLp::Impl::addRoundedCut(RoundedCapacityCut rounded, std::size_t start, std::size_t resource,
                                         double cap) {
  Cut cut;
  cut.kind = Cut::Rounded;
  std::vector<int> index;
  std::vector<double> value;
  std::vector<std::pair<std::size_t, double>> kept;
  for (const auto& [a, k] : rounded.terms)
    if (column[a] >= 0) {  // a copy without some arcs (without()) keeps the others' coefficients
      index.push_back(column[a]);
      value.push_back(k);
      kept.emplace_back(a, k);
    }
  rounded.terms = std::move(kept);
  queueRow(index, value, -kRowInfinity, rounded.rhs);
  cut.rounded = std::move(rounded);
  cut.start = start;
  cut.resource = resource;
  cut.capacity = cap;
  cut.id = next_cut_id++;
  cuts.push_back(std::move(cut));
}

void OrienteeringLp::Impl::addSubtourCut(const SubtourSet& s) {
  std::size_t size = 0;
  for (char b : s.member) size += b ? 1 : 0;
  Cut cut;
  cut.member = s.member;
  cut.k = s.k;
  cut.kind = size * (size - 1) <= size * (n - size) ? Cut::Inner : Cut::Into;
  std::vector<int> index;
  std::vector<double> value;
  for (std::size_t i = 0; i < n; ++i) {
    const bool from_inside = cut.member[i] != 0;
    if (cut.kind == Cut::Inner ? !from_inside : from_inside)
      continue;  // inner: arcs within S; into: from outside
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && cut.member[j] && arc(i, j) >= 0) {
        index.push_back(arc(i, j));
        value.push_back(1.0);
      }
  }
  // With copies (Options::place), k stands for every copy of its place in S: a path visits at most one of
  // them, so x(A(S)) <= y(S) - y(copies of k's place in S) and x(delta^-(S)) >= y(those copies) hold.
  const auto of_k = [&](std::size_t i) { return i == s.k || (placed() && placeOf(i) == placeOf(s.k)); };
  for (std::size_t i = 0; i < n; ++i) {
    if (!cut.member[i] || (cut.kind == Cut::Inner) == of_k(i)) continue;
    index.push_back(y(i));
    value.push_back(-1.0);
  }
  if (cut.kind == Cut::Inner)
    queueRow(index, value, -kRowInfinity, 0.0);
  else
    queueRow(index, value, 0.0, kRowInfinity);
  cut.id = next_cut_id++;
  cuts.push_back(std::move(cut));
}

void OrienteeringLp::Impl::addCoverCut(std::vector<std::size_t> nodes) {
  std::sort(nodes.begin(), nodes.end());
  if (!cover_sets.insert(nodes).second) return;
  Cut cut;
  cut.kind = Cut::Cover;
  cut.member.assign(n, 0);
  std::vector<int> index;
  std::vector<double> value(nodes.size(), 1.0);
  for (std::size_t v : nodes) {
    cut.member[v] = 1;
    index.push_back(y(v));
  }
  cut.nodes = std::move(nodes);
  queueRow(index, value, -kRowInfinity, static_cast<double>(cut.nodes.size()) - 1.0);
  cut.id = next_cut_id++;
  cuts.push_back(std::move(cut));
}

}  // namespace pdm
