// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/mission_upper_bound.h"

#include <algorithm>
#include <cmath>
#include <vector>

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
  const LegCostMatrix legs = model.legCostLowerBounds();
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

// The arcs of a known route (waypoint ids after the start) in the graph, n x n; those it cannot name are
// left out (the LP then only starts without them).
std::vector<char> routeArcs(const MissionGraph& g, const std::vector<int>& route) {
  const std::size_t n = g.ids.size();
  std::vector<char> arcs(n * n, 0);
  std::size_t at = 0;
  for (int id : route) {
    const auto it = std::find(g.ids.begin() + 1, g.ids.end(), id);
    if (it == g.ids.end() || id <= 0) break;
    const auto next = static_cast<std::size_t>(it - g.ids.begin());
    arcs[at * n + next] = 1;
    at = next;
  }
  if (at != g.end) arcs[at * n + g.end] = 1;  // a terminal into the virtual end
  return arcs;
}

}  // namespace

MissionUpperBound missionUpperBound(const ReplanningProblem& problem, const FlightModel& model,
                                    const MissionBoundOptions& options) {
  MissionUpperBound out;
  const MissionGraph g = buildGraph(problem, model);
  const std::size_t n = g.ids.size();
  OrienteeringLp::Options lp_options;
  lp_options.pricing_from_nodes = options.pricing_from_nodes;
  lp_options.initial_arcs = routeArcs(g, options.known_route);
  OrienteeringLp lp(g.reward, {OrienteeringLp::Resource{g.cost}}, g.end, std::move(lp_options));
  OrienteeringLp::Query q;
  q.start = 0;
  q.open.assign(n, 1);
  q.capacity = {model.costBudget(problem.start)};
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
