// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/mission_upper_bound.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "mission/heading_sector_costs.h"
#include "mission/leg_cost_matrix.h"
#include "planning/orienteering_bnb.h"
#include "planning/orienteering_lp.h"
#include "planning/reward_step.h"

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The relaxation's graph: node 0 the start state, then the candidates, then the terminals; with more than
// one terminal a last node that every terminal (and nothing else) reaches at no cost, the path's one end.
struct MissionGraph {
  std::vector<int> ids;  // per node; the start's and the virtual end's are LegCostMatrix::kStart / 0
  std::vector<double> reward;
  std::vector<double> cost;  // n x n, joules (or metres on the kinematic rung)
  std::size_t end = 0;
  std::vector<std::size_t> place;  // per node, the place it is a copy of (empty: each node its own)
};

MissionGraph buildGraph(const ReplanningProblem& p, const FlightModel& model) {
  MissionGraph g;
  g.ids.push_back(LegCostMatrix::kStart);
  for (int id : p.candidates) g.ids.push_back(id);
  const std::size_t first_terminal = g.ids.size();
  for (int id : p.terminals) g.ids.push_back(id);
  const bool virtual_end = p.terminals.size() > 1;
  if (virtual_end) g.ids.push_back(0);
  const std::size_t n = g.ids.size();
  g.end = virtual_end ? n - 1 : first_terminal;
  // What a visit adds: a place's reward the first time it is reached (core/sim/simulator.cpp); a rally
  // point's landing target carries minus home's reward, which the start already holds.
  g.reward.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    const Waypoint* w = g.ids[i] > 0 ? p.findPlace(g.ids[i]) : nullptr;
    if (w != nullptr && !p.start.hasVisited(w->id)) g.reward[i] = w->reward;
  }
  const LegCostMatrix legs = model.certificateLegCosts();
  g.cost.assign(n * n, kInf);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 1; j < n; ++j) {
      if (i == j) continue;
      const bool into_end = j == g.end && virtual_end;
      const bool from_terminal = i >= first_terminal;  // a route ends at its first terminal
      if (into_end) {
        if (from_terminal) g.cost[i * n + j] = 0.0;
      } else if (!from_terminal) {
        // A lower bound of the leg's cost; unknown legs (a rally point's landing target) cost at least 0.
        g.cost[i * n + j] = std::max(0.0, legs.leg(g.ids[i], g.ids[j]));
      }
    }
  return g;
}

// The same graph with each candidate in one copy per heading sector it may be reached in (docs/planning.md
// section 17): node 0 the start, then candidate k's copies 1 + k Q + s, then the terminals (and the virtual
// end). A leg from copy (k, s) costs at least the sector's bound and leads to the copies of the sectors it
// arrives in; a route reaches each waypoint with one heading, so it is a path of this graph through one copy
// of each place it visits, and the LP's place rows keep it to one.
MissionGraph buildSectorGraph(const ReplanningProblem& p, const FlightModel& model,
                              const HeadingSectorCosts& h) {
  const MissionGraph flat = buildGraph(p, model);  // the heading-free costs, the terminals, the rewards
  const std::size_t flat_n = flat.ids.size(), m = p.candidates.size();
  const auto q = static_cast<std::size_t>(h.sectors);
  MissionGraph g;
  // The candidates (flat nodes 1 .. m) are copied, the start and the terminals are not.
  const auto copied = [m](std::size_t f) { return f >= 1 && f <= m; };
  std::vector<std::size_t> first_copy(flat_n), copies(flat_n, 1);
  for (std::size_t f = 0; f < flat_n; ++f) {
    first_copy[f] = g.ids.size();
    if (copied(f)) copies[f] = q;
    for (std::size_t c = 0; c < copies[f]; ++c) {
      g.ids.push_back(flat.ids[f]);
      g.reward.push_back(flat.reward[f]);
      g.place.push_back(f);
    }
  }
  const std::size_t n = g.ids.size();
  g.end = first_copy[flat.end];
  auto slot = [](const std::vector<int>& ids, int id) {
    return static_cast<std::size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin());
  };
  std::vector<std::size_t> from_slot(flat_n), to_slot(flat_n);
  for (std::size_t f = 0; f < flat_n; ++f) {
    from_slot[f] = slot(h.from_ids, flat.ids[f]);
    to_slot[f] = slot(h.to_ids, flat.ids[f]);
  }
  g.cost.assign(n * n, kInf);
  // Arc into place b's copies: into those `leg` arrives in (every copy when b has one or the leg is unknown).
  auto link = [&](std::size_t from_node, std::size_t b, double heading_free,
                  const HeadingSectorCosts::Leg* leg) {
    if (!std::isfinite(heading_free)) return;
    if (leg != nullptr && !std::isfinite(leg->cost)) return;  // no heading of the sector flies it
    const double cost = leg != nullptr ? std::max(heading_free, leg->cost) : heading_free;
    const bool by_sector = leg != nullptr && copied(b);
    const std::size_t count = by_sector ? leg->count : copies[b];
    for (std::size_t c = 0; c < count; ++c) {
      const std::size_t copy = by_sector ? (leg->first + c) % q : c;
      g.cost[from_node * n + first_copy[b] + copy] = cost;
    }
  };
  for (std::size_t a = 0; a < flat_n; ++a)
    for (std::size_t b = 0; b < flat_n; ++b) {
      if (a == b) continue;
      const double heading_free = flat.cost[a * flat_n + b];
      const bool known_to = to_slot[b] < h.to_ids.size();
      if (a == 0) {
        link(0, b, heading_free, known_to ? &h.from_start[to_slot[b]] : nullptr);
        continue;
      }
      for (std::size_t c = 0; c < copies[a]; ++c) {
        const bool known = known_to && copied(a) && from_slot[a] < h.from_ids.size();
        link(first_copy[a] + c, b, heading_free,
             known ? &h.leg(from_slot[a], static_cast<int>(c), to_slot[b]) : nullptr);
      }
    }
  return g;
}

// The arcs of a known route (waypoint ids after the start) in the graph, n x n, between every copy of each
// place and the next's; those it cannot name are left out (the LP then only starts without them).
std::vector<char> routeArcs(const MissionGraph& g, const std::vector<int>& route) {
  const std::size_t n = g.ids.size();
  std::vector<char> arcs(n * n, 0);
  std::vector<std::size_t> at{0};
  auto connect = [&](const std::vector<std::size_t>& to) {
    for (std::size_t a : at)
      for (std::size_t b : to) arcs[a * n + b] = 1;
    at = to;
  };
  for (int id : route) {
    std::vector<std::size_t> next;
    for (std::size_t v = 1; v < n && id > 0; ++v)
      if (g.ids[v] == id) next.push_back(v);
    if (next.empty()) break;
    connect(next);
  }
  if (std::find(at.begin(), at.end(), g.end) == at.end())
    connect({g.end});  // a terminal into the virtual end
  return arcs;
}

}  // namespace

MissionUpperBound missionUpperBound(const ReplanningProblem& problem, const FlightModel& model,
                                    const MissionBoundOptions& options) {
  MissionUpperBound out;
  const std::optional<HeadingSectorCosts> sectors =
      options.heading_sectors > 0 ? model.headingSectorCosts(options.heading_sectors, options.threads)
                                  : std::nullopt;
  const MissionGraph g = sectors ? buildSectorGraph(problem, model, *sectors) : buildGraph(problem, model);
  out.sectors = sectors ? sectors->sectors : 0;
  const std::size_t n = g.ids.size();
  OrienteeringLp::Options lp_options;
  lp_options.pricing_from_nodes = options.pricing_from_nodes;
  lp_options.initial_arcs = routeArcs(g, options.known_route);
  lp_options.place = g.place;
  OrienteeringLp lp(g.reward, {OrienteeringLp::Resource{g.cost}}, g.end, std::move(lp_options));
  OrienteeringLp::Query q;
  q.start = 0;
  q.open.assign(n, 1);
  q.capacity = {model.certificateBudget(problem.start)};
  q.count_end = true;
  q.stop_requested = options.stop_requested;
  const double step = wholeRewardStep(g.reward);
  const auto round_down = [step](double b) { return roundDownToStep(b, step); };
  const double start_reward = problem.start.reward;
  const double floor = std::isfinite(options.floor) ? options.floor - start_reward : -kInf;
  OrienteeringBranchAndBound bnb(lp);
  // The root to convergence (or the stop): its bound is what the certificate rests on, and what fixes
  // arcs for the whole search.
  bnb.setRootRounds(options.root_rounds);
  const OrienteeringBranchAndBound::Answer a = bnb.solve(q, floor, options.node_limit, round_down);
  out.nodes = a.nodes;
  out.complete = a.complete;
  out.root_converged = a.root.solved && a.root.converged;
  out.root_s = a.root_s;
  out.priced = lp.priced();
  out.columns = static_cast<long>(lp.columns() - n);
  for (double c : g.cost) out.arcs += std::isfinite(c) ? 1 : 0;
  if (a.root.solved) out.root_bound = start_reward + (a.root.feasible ? round_down(a.root.bound) : -kInf);
  out.bound = start_reward + a.bound;
  return out;
}

}  // namespace pdm
