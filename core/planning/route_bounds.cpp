// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/route_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planning/fractional_knapsack.h"
#include "planning/heading_leg_bound.h"
#include "planning/subset_completion_bound.h"

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kVoltageBands = 8;
constexpr int kHome = -2;  // position code of home among a node's successors

// Smallest and second smallest of a row, with the position of the smallest.
struct TwoBest {
  double first = kInf, second = kInf;
  int arg = -1;
  void add(double v, int pos) {
    if (v < first) {
      second = first;
      first = v;
      arg = pos;
    } else if (v < second) {
      second = v;
    }
  }
  [[nodiscard]] double without(int pos) const { return arg == pos ? second : first; }
};

// The problem's places (waypoints, then rally points); a problem built by hand may only have its scenario.
const std::vector<Waypoint>& placesOf(const ReplanningProblem& p) {
  return p.places.empty() ? p.scenario.waypoints : p.places;
}

}  // namespace

// What the relaxation needs at one node, per unvisited waypoint (by position in `items`).
struct RouteBounds::Weights {
  std::vector<int> items;      // waypoint indices
  std::vector<double> e1, h1;  // first leg from the node's state (inf: cannot be flown)
  double e1_home = kInf, h1_home = kInf;
  std::vector<double> e_in, h_in;             // min over the other unvisited waypoints of the static leg in
  std::vector<TwoBest> e_out, h_out;          // over the other unvisited waypoints and home, static legs out
  double e_home_in = kInf, h_home_in = kInf;  // min over the unvisited of the static leg home
  std::vector<bool> reachable;                // energy reachability from the node, shortest-path closed
};

RouteBounds::~RouteBounds() = default;

RouteBounds::RouteBounds(std::shared_ptr<const ReplanningProblem> problem, const Options& options)
    : problem_(std::move(problem)),
      battery_(problem_->model->battery(), problem_->start.battery.q_b),
      legs_(*problem_) {
  const auto& wps = placesOf(*problem_);
  n_ = wps.size();
  home_ = indexOf(problem_->home_id);
  for (int t : problem_->terminals) terminals_.push_back(static_cast<std::size_t>(indexOf(t)));
  for (const Waypoint& w : wps) reward_.push_back(w.reward);
  noise_ = problem_->disturbance && problem_->disturbance->hasNoise();
  point_first_legs_ = options.point_first_legs;

  const double v_top = battery_.maxVoltage(problem_->start.battery.q_b);
  const double v_low = std::min(v_top, battery_.maxVoltage(battery_.floorCharge()));
  for (std::size_t k = 0; k < kVoltageBands; ++k)
    band_voltage_.push_back(v_top - (v_top - v_low) * static_cast<double>(k) / (kVoltageBands - 1));

  energy_.assign(n_ * n_, kInf);
  heat_.assign(kVoltageBands, std::vector<double>(n_ * n_, kInf));
  heat_bounded_.assign(kVoltageBands, true);
  for (std::size_t i = 0; i < n_; ++i) {
    for (std::size_t j = 0; j < n_; ++j) {
      if (i == j) continue;
      const LegProfile profile = legs_.profileBetween(wps[i], wps[j]);
      for (std::size_t b = 0; b < kVoltageBands; ++b) {
        const LegCost c = legs_.cost(profile, band_voltage_[b]);
        if (b == 0) energy_[i * n_ + j] = c.energy_j;
        heat_[b][i * n_ + j] = c.heat_j;
        if (!std::isfinite(c.heat_j)) heat_bounded_[b] = false;
      }
    }
  }
  // Direct legs need not obey the triangle inequality (a speed change, a helix): close under shortest paths.
  shortest_ = energy_;
  for (std::size_t i = 0; i < n_; ++i) shortest_[i * n_ + i] = 0.0;
  for (std::size_t k = 0; k < n_; ++k)
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = 0; j < n_; ++j)
        shortest_[i * n_ + j] =
            std::min(shortest_[i * n_ + j], shortest_[i * n_ + k] + shortest_[k * n_ + j]);

  for (double r : reward_)
    if (r != std::round(r) || std::abs(r) > 1e9) whole_rewards_ = false;
  const bool fault_to_come =
      std::any_of(problem_->timed_faults.begin(), problem_->timed_faults.end(),
                  [&](const TimedFault& f) { return f.onset_s > problem_->start.t_s; });
  const std::size_t m = problem_->candidates.size();
  // The table's leg geometry is calm air's direct legs ending at home, and knows no process noise.
  const bool fenced = problem_->scenario.geofence && !problem_->scenario.geofence->empty();
  if (options.completion_table && !fault_to_come && legs_.calm() && !noise_ && !fenced &&
      problem_->terminals.size() == 1 && SectorCompletionTable::fits(m, options.table)) {
    candidate_position_.assign(n_, -1);
    std::vector<double> rewards;
    for (std::size_t i = 0; i < m; ++i) {
      candidate_position_[static_cast<std::size_t>(indexOf(problem_->candidates[i]))] = static_cast<int>(i);
      rewards.push_back(problem_->waypoint(problem_->candidates[i]).reward);
    }
    WorkerPool pool(options.threads);
    heading_ = std::make_unique<HeadingLegBound>(*problem_, legs_, &pool);
    table_ = std::make_unique<SectorCompletionTable>(*problem_, *heading_, options.table, &pool);
    subset_ = std::make_unique<SubsetCompletionBound>(*table_, battery_, problem_->model->battery(), rewards);
  }
}

int RouteBounds::indexOf(int id) const {
  const auto& wps = placesOf(*problem_);
  for (std::size_t i = 0; i < wps.size(); ++i)
    if (wps[i].id == id) return static_cast<int>(i);
  throw std::out_of_range("RouteBounds: no waypoint with id " + std::to_string(id));
}

std::size_t RouteBounds::bandFor(double max_voltage_v) const {
  std::size_t b = 0;
  while (b + 1 < band_voltage_.size() && band_voltage_[b + 1] >= max_voltage_v) ++b;
  return b;
}

double RouteBounds::toTerminal(const std::vector<double>& table, std::size_t a) const {
  double best = kInf;
  for (std::size_t t : terminals_) best = std::min(best, table[a * n_ + t]);
  return best;
}

LegCost RouteBounds::firstLeg(const VehicleState& s, int to_id) const {
  return firstLegFrom(s, problem_->waypoint(to_id), battery_.maxVoltage(s.battery.q_b));
}

LegCost RouteBounds::firstLegFrom(const VehicleState& s, const Waypoint& to, double v_max) const {
  return point_first_legs_ ? legs_.cost(legs_.profileFromPoint(s, to), v_max) : legs_.fromState(s, to, v_max);
}

LegCost RouteBounds::staticLeg(int from_id, int to_id, const VehicleState& s) const {
  const std::size_t i = indexOf(from_id), j = indexOf(to_id);
  const std::size_t b = bandFor(battery_.maxVoltage(s.battery.q_b));
  return {energy_[i * n_ + j], heat_[b][i * n_ + j], true};
}

// Every completion flies one leg into each waypoint it visits and one into home, and one leg out of the
// node and out of each waypoint. So the completion's energy is at least (In) the sum of the cheapest legs
// in, (Out) the sum of the cheapest legs out, or (Half) the mean of both; likewise for the thermal weight.
// For each, a fractional knapsack on a non-negative combination of the two budgets bounds the reward;
// every one of them is admissible, so the smallest is taken. `skip` < 0: the node itself; otherwise the
// child whose next waypoint is items[skip], before its leg is flown (its budgets already reduced).
double RouteBounds::relaxation(const Weights& w, int skip, double energy_cap, double heat_cap,
                               bool use_heat) const {
  const bool node = skip < 0;
  const std::size_t m = w.items.size();
  std::vector<double> ein(m), eout(m), hin(m), hout(m);
  std::vector<bool> ok(m, false);
  for (std::size_t i = 0; i < m; ++i) {
    if (static_cast<int>(i) == skip) continue;
    ein[i] = node ? std::min(w.e1[i], w.e_in[i]) : w.e_in[i];
    hin[i] = node ? std::min(w.h1[i], w.h_in[i]) : w.h_in[i];
    eout[i] = node ? w.e_out[i].first : w.e_out[i].without(skip);
    hout[i] = node ? w.h_out[i].first : w.h_out[i].without(skip);
    const std::size_t k = static_cast<std::size_t>(w.items[i]);
    const bool reach =
        node ? w.reachable[i]
             : shortest_[static_cast<std::size_t>(w.items[skip]) * n_ + k] + toTerminal(shortest_, k) <=
                   energy_cap;
    ok[i] = reach && std::isfinite(ein[i]) && std::isfinite(eout[i]);
  }
  double e_home = node ? std::min(w.e1_home, w.e_home_in) : w.e_home_in;
  double h_home = node ? std::min(w.h1_home, w.h_home_in) : w.h_home_in;
  double e_cur = kInf, h_cur = kInf;
  if (node) {
    e_cur = w.e1_home;
    h_cur = w.h1_home;
    for (std::size_t i = 0; i < m; ++i) {
      e_cur = std::min(e_cur, w.e1[i]);
      h_cur = std::min(h_cur, w.h1[i]);
    }
  } else {
    e_cur = w.e_out[skip].first;
    h_cur = w.h_out[skip].first;
  }

  const double lambdas_heat[] = {1.0, 0.75, 0.5, 0.25, 0.0};
  const double lambdas_plain[] = {1.0};
  const std::size_t n_lambda = use_heat ? 5 : 1;
  const double* lambdas = use_heat ? lambdas_heat : lambdas_plain;
  // Fixed positive scales (not the capacities left, which can be negative for heat) put the two budgets on
  // a par; the combined constraint is a non-negative sum of the two, so it holds for every feasible set.
  const double scale_e = 1.0 / std::max(energy_cap, 1.0);
  const double scale_h = 1.0 / std::max(std::abs(heat_cap), 1.0);
  double best = kInf;
  std::vector<KnapsackItem> items;
  items.reserve(m);
  for (int variant = 0; variant < 3; ++variant) {
    auto pick = [variant](double in, double out) {
      return variant == 0 ? in : variant == 1 ? out : 0.5 * (in + out);
    };
    const double ce = energy_cap - pick(e_home, e_cur);
    const double ch = heat_cap - pick(h_home, h_cur);
    // Energy weights are never negative: if the cheapest way home alone does not fit, nothing does. Heat
    // weights can be (cooling legs), so a negative heat margin is left to the knapsack.
    if (ce < 0.0) return -kInf;
    for (std::size_t l = 0; l < n_lambda; ++l) {
      const double lambda = lambdas[l];
      double capacity = lambda * scale_e * ce;
      if (lambda < 1.0) capacity += (1.0 - lambda) * scale_h * ch;
      items.clear();
      for (std::size_t i = 0; i < m; ++i) {
        if (!ok[i]) continue;
        double weight = lambda * scale_e * pick(ein[i], eout[i]);
        if (lambda < 1.0) weight += (1.0 - lambda) * scale_h * pick(hin[i], hout[i]);
        items.push_back({reward_[static_cast<std::size_t>(w.items[i])], weight});
      }
      best = std::min(best, fractionalKnapsack(items, capacity));
      if (best == -kInf) return best;
    }
  }
  return best;
}

RouteBounds::NodeBounds RouteBounds::rewardOnlyBounds(const VehicleState& s,
                                                      const std::vector<int>& unvisited) const {
  NodeBounds out;
  double all = s.reward;
  for (int id : unvisited) all += reward_[static_cast<std::size_t>(indexOf(id))];
  out.upper_bound = all;
  out.child_bound.assign(unvisited.size(), all);
  return out;
}

void RouteBounds::firstLegWeights(const VehicleState& s, double v_max, Weights& w,
                                  std::vector<double>& e1_end, std::vector<double>& h1_end,
                                  bool& use_heat) const {
  const auto& wps = placesOf(*problem_);
  const std::size_t m = w.items.size();
  auto first = [&](std::size_t idx, double& e, double& h) {
    const LegCost c = firstLegFrom(s, wps[idx], v_max);
    e = c.flyable ? c.energy_j : kInf;
    h = c.flyable ? c.heat_j : kInf;
    if (c.flyable && !std::isfinite(c.heat_j)) use_heat = false;
  };
  w.e1.resize(m);
  w.h1.resize(m);
  for (std::size_t i = 0; i < m; ++i) first(static_cast<std::size_t>(w.items[i]), w.e1[i], w.h1[i]);
  // The way out of the node into any terminal: the cheapest (energy and heat each) bounds whichever is taken.
  e1_end.assign(terminals_.size(), 0.0);
  h1_end.assign(terminals_.size(), 0.0);
  for (std::size_t t = 0; t < terminals_.size(); ++t) {
    first(terminals_[t], e1_end[t], h1_end[t]);
    w.e1_home = std::min(w.e1_home, e1_end[t]);
    w.h1_home = std::min(w.h1_home, h1_end[t]);
  }
}

void RouteBounds::staticLegWeights(const std::vector<double>& heat, Weights& w) const {
  const std::size_t m = w.items.size();
  w.e_in.assign(m, kInf);
  w.h_in.assign(m, kInf);
  w.e_out.assign(m, {});
  w.h_out.assign(m, {});
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t a = static_cast<std::size_t>(w.items[i]);
    for (std::size_t j = 0; j < m; ++j) {
      if (i == j) continue;
      const std::size_t b = static_cast<std::size_t>(w.items[j]);
      w.e_in[i] = std::min(w.e_in[i], energy_[b * n_ + a]);
      w.h_in[i] = std::min(w.h_in[i], heat[b * n_ + a]);
      w.e_out[i].add(energy_[a * n_ + b], static_cast<int>(j));
      w.h_out[i].add(heat[a * n_ + b], static_cast<int>(j));
    }
    w.e_out[i].add(toTerminal(energy_, a), kHome);
    w.h_out[i].add(toTerminal(heat, a), kHome);
    w.e_home_in = std::min(w.e_home_in, toTerminal(energy_, a));
    w.h_home_in = std::min(w.h_home_in, toTerminal(heat, a));
  }
}

void RouteBounds::markReachable(double energy_cap, Weights& w) const {
  const std::size_t m = w.items.size();
  w.reachable.assign(m, false);
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t a = static_cast<std::size_t>(w.items[i]);
    double to = kInf;
    for (std::size_t j = 0; j < m; ++j)
      to = std::min(to, w.e1[j] + shortest_[static_cast<std::size_t>(w.items[j]) * n_ + a]);
    w.reachable[i] = to + toTerminal(shortest_, a) <= energy_cap;
  }
}

RouteBounds::NodeBounds RouteBounds::evaluate(const VehicleState& s, const std::vector<int>& unvisited,
                                              double cutoff) const {
  if (noise_) return rewardOnlyBounds(s, unvisited);
  const double energy_cap = energyBudget(s);
  const double heat_cap = heatBudget(s);
  const double v_max = battery_.maxVoltage(s.battery.q_b);
  const std::size_t band = bandFor(v_max);

  Weights w;
  const std::size_t m = unvisited.size();
  for (int id : unvisited) w.items.push_back(indexOf(id));
  bool use_heat = heat_bounded_[band] && std::isfinite(heat_cap);
  std::vector<double> e1_end, h1_end;
  firstLegWeights(s, v_max, w, e1_end, h1_end, use_heat);
  staticLegWeights(heat_[band], w);
  markReachable(energy_cap, w);

  NodeBounds out;
  for (std::size_t t = 0; t < terminals_.size(); ++t)
    out.terminal_reachable.push_back(std::isfinite(e1_end[t]) && e1_end[t] <= energy_cap &&
                                     (!use_heat || h1_end[t] <= heat_cap));
  out.home_reachable = out.terminal_reachable.front();
  out.upper_bound = s.reward + relaxation(w, -1, energy_cap, heat_cap, use_heat);
  out.child_bound.assign(m, -kInf);
  for (std::size_t i = 0; i < m; ++i) {
    if (!std::isfinite(w.e1[i]) || w.e1[i] > energy_cap || (use_heat && w.h1[i] > heat_cap)) continue;
    const double r = reward_[static_cast<std::size_t>(w.items[i])];
    out.child_bound[i] =
        s.reward + r + relaxation(w, static_cast<int>(i), energy_cap - w.e1[i], heat_cap - w.h1[i], use_heat);
  }
  if (table_) tableBounds(s, w, energy_cap, cutoff, out);
  return out;
}

// The completion table's bounds, and the smaller of them and the knapsack's (each is admissible). A margin
// bound holds for the routes of exactly the bound's reward, so it is kept only where the table's bound is
// the one taken.
void RouteBounds::tableBounds(const VehicleState& s, const Weights& w, double energy_cap, double cutoff,
                              NodeBounds& out) const {
  const auto& wps = placesOf(*problem_);
  std::uint32_t open = 0;
  for (int idx : w.items) {
    const int pos = candidate_position_[static_cast<std::size_t>(idx)];
    if (pos < 0) return;  // not a candidate of the problem: the table knows nothing of it
    open |= std::uint32_t{1} << pos;
  }
  const std::size_t m = w.items.size();
  out.child_margin_bound.assign(m, kInf);
  double node_reward = -kInf, node_margin = -kInf;
  auto better = [](double r, double mg, double best_r, double best_mg) {
    return r > best_r || (r == best_r && mg > best_mg);
  };
  if (std::isfinite(w.e1_home) && w.e1_home <= energy_cap) {
    node_reward = s.reward;
    node_margin = out.home_margin_bound = subset_->marginAfter(energy_cap, w.e1_home);
  }
  for (std::size_t i = 0; i < m; ++i) {
    if (!(out.child_bound[i] > -kInf)) continue;
    const std::size_t idx = static_cast<std::size_t>(w.items[i]);
    const SubsetCompletionBound::Result r =
        subset_->viaFirst(open, static_cast<std::size_t>(candidate_position_[idx]), w.e1[i],
                          heading_->arrivalFromState(s, wps[idx]), energy_cap, cutoff - s.reward);
    const double bound = r.below ? std::nextafter(cutoff, -kInf) : s.reward + r.reward;
    if (better(bound, r.margin, node_reward, node_margin)) {
      node_reward = bound;
      node_margin = r.margin;
    }
    if (bound <= out.child_bound[i]) {
      out.child_bound[i] = bound;
      out.child_margin_bound[i] = r.margin;
    } else if (whole_rewards_) {
      out.child_bound[i] = std::floor(out.child_bound[i] + 1e-9);
    }
  }
  if (node_reward <= out.upper_bound) {
    out.upper_bound = node_reward;
    out.margin_bound = node_margin;
  } else if (whole_rewards_) {
    out.upper_bound = std::floor(out.upper_bound + 1e-9);
  }
}

}  // namespace pdm
