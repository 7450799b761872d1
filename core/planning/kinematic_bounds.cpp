// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/kinematic_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "planning/kinematic_model.h"
#include "planning/orienteering_bnb.h"
#include "planning/orienteering_lp.h"
#include "planning/reward_step.h"

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

KinematicBounds::KinematicBounds(const KinematicModel& model, const BoundOptions& options)
    : n_(model.size()), length_(model.lengths()), budget_(model.budget()) {
  const ReplanningProblem& p = model.problem();
  for (const Waypoint& w : p.scenario.waypoints) {
    ids_.push_back(w.id);
    reward_.push_back(w.reward);
  }
  end_ = model.indexOf(p.terminals.front());
  stop_requested_ = options.stop_requested;
  tolerance_ = 1e-9 * std::max(1.0, std::abs(budget_));
  reward_gcd_ = wholeRewardStep(reward_);
  shortest_ = length_;
  for (std::size_t k = 0; k < n_; ++k)
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = 0; j < n_; ++j)
        shortest_[i * n_ + j] =
            std::min(shortest_[i * n_ + j], shortest_[i * n_ + k] + shortest_[k * n_ + j]);
  if (options.strong && n_ >= 2) {
    lp_ = std::make_unique<OrienteeringLp>(reward_, std::vector<OrienteeringLp::Resource>{{length_}}, end_);
    // A mirror and a reversal of the instance, for the orbital branching of the LP's search.
    symmetries_ = findSymmetries(reward_, {length_}, indexOf(p.start.last_waypoint_id), end_);
  }
}

KinematicBounds::~KinematicBounds() = default;

std::size_t KinematicBounds::indexOf(int id) const {
  for (std::size_t i = 0; i < n_; ++i)
    if (ids_[i] == id) return i;
  return n_;
}

double KinematicBounds::roundDown(double completion) const {
  return roundDownToStep(completion, reward_gcd_);
}

NodeBounds KinematicBounds::evaluate(const VehicleState& s, const std::vector<int>& unvisited,
                                     double cutoff) const {
  NodeBounds out;
  const std::size_t v = indexOf(s.last_waypoint_id);
  const double left = budget_ - s.t_s;
  const double room = left + tolerance_;
  const bool end_open = !s.hasVisited(ids_[end_]);
  const double end_reward = end_open ? reward_[end_] : 0.0;
  out.home_reachable = length_[v * n_ + end_] <= room;
  out.child_bound.assign(unvisited.size(), -kInf);
  if (v >= n_ || shortest_[v * n_ + end_] > room) {
    out.upper_bound = -kInf;
    return out;
  }
  // Reachability: a waypoint counts only when start -> it -> end fits, through shortest paths.
  std::vector<std::size_t> items;
  std::vector<char> reachable(n_, 0);
  double sum = 0.0;
  for (int id : unvisited) {
    const std::size_t u = indexOf(id);
    items.push_back(u);
    if (u < n_ && shortest_[v * n_ + u] + shortest_[u * n_ + end_] <= room) {
      reachable[u] = 1;
      sum += reward_[u];
    }
  }
  out.upper_bound = s.reward + roundDown(end_reward + sum);
  for (std::size_t c = 0; c < items.size(); ++c) {
    const std::size_t u = items[c];
    if (u >= n_ || !reachable[u]) continue;
    const double after = room - length_[v * n_ + u];
    if (shortest_[u * n_ + end_] > after) continue;
    double more = 0.0;
    for (std::size_t w : items)
      if (w != u && w < n_ && reachable[w] && shortest_[u * n_ + w] + shortest_[w * n_ + end_] <= after)
        more += reward_[w];
    out.child_bound[c] = s.reward + roundDown(end_reward + reward_[u] + more);
  }
  if (lp_ && out.upper_bound >= cutoff) sharpen(s, v, items, reachable, end_open, left, cutoff, out);
  return out;
}

// The LP relaxation over the reachable waypoints, and a bounded branch and bound on it where the relaxation
// alone cannot cut (planning/orienteering_bnb.h); each of their bounds replaces the cheaper one it beats.
void KinematicBounds::sharpen(const VehicleState& s, std::size_t v, const std::vector<std::size_t>& items,
                              const std::vector<char>& reachable, bool end_open, double left, double cutoff,
                              NodeBounds& out) const {
  OrienteeringLp::Query q;
  q.start = v;
  q.open = reachable;
  q.capacity = {left};
  q.count_end = end_open;
  q.cutoff = cutoff - s.reward;
  q.stop_requested = stop_requested_;
  const auto round = [this](double b) { return roundDown(b); };
  OrienteeringLp::Result r;
  double node_bound = kInf;
  {
    std::lock_guard lock(lp_mutex_);
    r = lp_->quickBound(q);
    if (!r.solved || s.reward + roundDown(r.bound) >= cutoff) {
      OrienteeringBranchAndBound bnb(*lp_, symmetries_);
      // Only completions that beat the cutoff matter (a tie of reward cannot win: every route's margin is 1):
      // the answer is then the cutoff itself, or more.
      const double floor = std::isfinite(cutoff) ? cutoff - s.reward : -kInf;
      // At the start (nothing spent) the search's answer is the proof itself: no node limit. Below it, a
      // search per prefix starts its own tree (and cut loop) afresh, which is the costlier way to the same
      // proof (docs/planning.md section 13).
      const bool at_start = !(s.t_s > 0.0);
      const long limit = at_start ? std::numeric_limits<long>::max() : node_limit_;
      const OrienteeringBranchAndBound::Answer a = bnb.solve(q, floor, limit, round);
      if (a.root.solved) r = a.root;
      node_bound = a.bound;
    }
  }
  if (!r.solved && !std::isfinite(node_bound)) return;
  if (r.solved && !r.feasible) {
    out.upper_bound = -kInf;
    std::fill(out.child_bound.begin(), out.child_bound.end(), -kInf);
    return;
  }
  double ub = s.reward + roundDown(r.solved ? std::min(r.bound, node_bound) : node_bound);
  if (ub < out.upper_bound) out.upper_bound = ub;
  for (std::size_t c = 0; c < items.size(); ++c) {
    const std::size_t u = items[c];
    if (u >= n_ || !(out.child_bound[c] > -kInf)) continue;
    double cb = out.upper_bound;  // a child collects no more than its node
    if (r.solved) cb = std::min(cb, s.reward + roundDown(r.first_arc[u]));
    out.child_bound[c] = std::min(out.child_bound[c], cb);
  }
}

}  // namespace pdm
