// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/lns_walker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Annealing temperatures in units of the mean reward of an open waypoint.
constexpr double kHotTemperature = 3.0, kColdTemperature = 0.3;
// Adaptive weights: scores for a new best, a better route, an accepted one; the reaction; the period.
constexpr double kKickShare = 0.4;
// Now and then a destroy removes the whole route and the repair rebuilds it with more noise: short routes
// cannot move to another region of the map one small destroy at a time.
constexpr double kRebuildChance = 0.05;
constexpr long kMinRemoval = 4;
// Share of the iterations that also try to shorten the order by double bridges, and how many bridges.
constexpr double kShortenChance = 0.2;
constexpr int kShortenTrials = 10;
constexpr long kBridgeWindow = 30;  // the three cuts lie within this many body positions
constexpr int kExchangeRounds = 3;

}  // namespace

LnsWalker::LnsWalker(const SurrogateGraph& graph, double capacity, std::uint64_t seed,
                     const Settings& settings)
    : graph_(graph), capacity_(capacity), rng_(seed), settings_(settings), current_(graph), best_(graph) {
  tie_weight_ = 1e-3 * graph_.minPositiveReward();
}

double LnsWalker::objective(const SurrogateTour& t) const {
  const double slack = capacity_ > 0.0 ? (capacity_ - t.cost()) / capacity_ : 0.0;
  return t.reward() + tie_weight_ * slack;
}

double LnsWalker::temperature() const {
  const double phase = static_cast<double>(iteration_ % std::max(1L, settings_.cooling)) /
                       static_cast<double>(std::max(1L, settings_.cooling));
  return graph_.meanOpenReward() * kHotTemperature * std::pow(kColdTemperature / kHotTemperature, phase);
}

void LnsWalker::repair(SurrogateTour& t, double noise, const std::vector<char>* banned) {
  struct Option {
    std::size_t node, after;  // insert after `after` (the start or a body node)
    double delta;
  };
  std::vector<Option> options;
  for (std::size_t u : graph_.open()) {
    if (t.contains(u) || (banned && (*banned)[u])) continue;
    const auto ins = t.nearInsertion(u);
    options.push_back({u, t.at(ins.before), ins.delta});
  }
  const double floor = 1e-6 * std::max(1.0, capacity_);
  std::vector<double> jit(options.size());
  for (double& j : jit) j = jitter(noise);
  while (!options.empty()) {
    const double room = capacity_ - t.cost();
    std::size_t pick = options.size();
    double pick_ratio = -kInf;
    for (std::size_t k = 0; k < options.size(); ++k) {
      if (!(options[k].delta <= room)) continue;
      const double ratio = graph_.reward(options[k].node) / std::max(options[k].delta, floor) * jit[k];
      if (ratio > pick_ratio) {
        pick_ratio = ratio;
        pick = k;
      }
    }
    if (pick == options.size()) break;
    const Option chosen = options[pick];
    const std::size_t a = chosen.after, b = t.at(t.indexAfter(a) + 1);
    t.insert(chosen.node, t.indexAfter(a));
    options.erase(options.begin() + static_cast<long>(pick));
    jit.erase(jit.begin() + static_cast<long>(pick));
    // Only the edge a -> b changed: a -> u -> b. Options that used it are priced again.
    for (Option& o : options) {
      if (o.after == a) {
        const auto ins = t.nearInsertion(o.node);
        o = {o.node, t.at(ins.before), ins.delta};
        continue;
      }
      const std::size_t u = chosen.node, w = o.node;
      const double via_a = graph_.cost(a, w) + graph_.cost(w, u) - graph_.cost(a, u);
      const double via_u = graph_.cost(u, w) + graph_.cost(w, b) - graph_.cost(u, b);
      if (via_a < o.delta) o = {w, a, via_a};
      if (via_u < o.delta) o = {w, u, via_u};
    }
  }
}

bool LnsWalker::exchange(SurrogateTour& t) {
  // Reward per swap: the best outside node for each node on the route, priced on the route without it.
  std::vector<std::pair<double, std::size_t>> outside;
  for (std::size_t u : graph_.open())
    if (!t.contains(u)) outside.emplace_back(graph_.reward(u), u);
  if (outside.empty() || t.size() == 0) return false;
  std::sort(outside.begin(), outside.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<double> insertion(outside.size());
  for (std::size_t k = 0; k < outside.size(); ++k) insertion[k] = t.nearInsertion(outside[k].second).delta;
  double best_gain = 0.0;
  std::size_t best_v = 0, best_u = 0;
  bool found = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::size_t v = t.body()[i];
    const double saving = t.removalSaving(i);
    for (std::size_t k = 0; k < outside.size(); ++k) {
      const double gain = outside[k].first - graph_.reward(v);
      if (gain <= best_gain) break;  // sorted by reward: the rest gain less
      // Priced on the route with v still on it; checked exactly below.
      if (t.cost() - saving + insertion[k] <= capacity_ + 0.05 * saving) {
        SurrogateTour trial = t;
        trial.removeAt(i);
        const auto ins = trial.nearInsertion(outside[k].second);
        if (trial.cost() + ins.delta <= capacity_) {
          best_gain = gain;
          best_v = i;
          best_u = outside[k].second;
          found = true;
          break;
        }
      }
    }
  }
  if (!found) return false;
  t.removeAt(best_v);
  t.insert(best_u, t.nearInsertion(best_u).before);
  return true;
}

void LnsWalker::polish(SurrogateTour& t, double noise, const std::vector<char>* banned) {
  repair(t, noise, banned);
  t.improve();
  repair(t, 0.0);
  for (int k = 0; k < kExchangeRounds && exchange(t); ++k) {
    t.improve();
    repair(t, 0.0);
  }
}

void LnsWalker::shorten(SurrogateTour& t, int trials) {
  const auto m = static_cast<long>(t.size());
  if (m < 8) return;
  for (int k = 0; k < trials; ++k) {
    const long w = std::min(kBridgeWindow, m - 1);
    const long first = rng_.uniformInt(1, m - w);
    long cut[3];
    for (long& c : cut) c = rng_.uniformInt(first, first + w - 1);
    std::sort(cut, cut + 3);
    if (cut[0] == cut[1] || cut[1] == cut[2]) continue;
    SurrogateTour trial = t;
    trial.doubleBridge(static_cast<std::size_t>(cut[0]), static_cast<std::size_t>(cut[1]),
                       static_cast<std::size_t>(cut[2]));
    trial.improve();
    if (trial.cost() < t.cost() - 1e-9 * std::max(1.0, t.cost())) t = trial;
  }
}

void LnsWalker::fit(SurrogateTour& t) {
  while (t.size() > 0 && t.cost() > capacity_) {
    std::size_t worst = 0;
    double worst_ratio = kInf;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double ratio = graph_.reward(t.body()[i]) / std::max(1e-12, t.removalSaving(i));
      if (ratio < worst_ratio) {
        worst_ratio = ratio;
        worst = i;
      }
    }
    t.removeAt(worst);
  }
}

std::vector<char> LnsWalker::destroy(int op, SurrogateTour& t, std::size_t q) {
  const std::size_t m = t.size();
  std::vector<char> drop(graph_.size() + 1, 0);
  if (m == 0) return drop;
  q = std::min(q, m);
  const std::vector<std::size_t>& body = t.body();
  if (op == kRandom) {
    std::vector<std::size_t> idx(body);
    for (std::size_t i = 0; i < q; ++i)
      std::swap(idx[i], idx[i + static_cast<std::size_t>(rng_.uniformInt(0, static_cast<long>(m - i) - 1))]);
    for (std::size_t i = 0; i < q; ++i) drop[idx[i]] = 1;
  } else if (op == kWorst) {
    std::vector<std::pair<double, std::size_t>> ratio;
    for (std::size_t i = 0; i < m; ++i)
      ratio.emplace_back(
          graph_.reward(body[i]) / std::max(1e-12, t.removalSaving(i)) * jitter(settings_.noise), body[i]);
    std::partial_sort(ratio.begin(), ratio.begin() + static_cast<long>(q), ratio.end());
    for (std::size_t i = 0; i < q; ++i) drop[ratio[i].second] = 1;
  } else if (op == kStretch) {
    const auto first = static_cast<std::size_t>(rng_.uniformInt(0, static_cast<long>(m - q)));
    for (std::size_t i = first; i < first + q; ++i) drop[body[i]] = 1;
  } else {
    const std::size_t seed = body[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<long>(m) - 1))];
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t v : body) near.emplace_back(graph_.cost(seed, v) + graph_.cost(v, seed), v);
    std::partial_sort(near.begin(), near.begin() + static_cast<long>(q), near.end());
    for (std::size_t i = 0; i < q; ++i) drop[near[i].second] = 1;
  }
  t.removeIf([&](std::size_t v) { return drop[v] != 0; });
  return drop;
}

void LnsWalker::consider(const SurrogateTour& t) {
  if (t.cost() > capacity_) return;
  if (objective(t) > objective(best_) + 1e-12) {
    best_ = t;
    improved_ = true;
    since_best_ = 0;
  }
}

void LnsWalker::construct() {
  SurrogateTour t(graph_);
  polish(t, 0.0);
  fit(t);
  current_ = t;
  consider(t);
  improved_ = true;  // even the empty route is worth offering
}

void LnsWalker::kick() {
  since_best_ = 0;
  iteration_ = 0;
  SurrogateTour t = best_;
  destroy(kRandom, t,
          std::max<std::size_t>(2, static_cast<std::size_t>(kKickShare * static_cast<double>(t.size()))));
  polish(t, 2.0 * settings_.noise);
  fit(t);
  current_ = t;
  consider(t);
}

void LnsWalker::lowerCapacity(double capacity) {
  capacity_ = std::min(capacity_, capacity);
  fit(best_);
  fit(current_);
  improved_ = true;
}

void LnsWalker::iterate() {
  ++iteration_;
  if (++since_best_ > settings_.stagnation) {
    kick();
    return;
  }
  const int op = weights_.draw(rng_);
  SurrogateTour t = current_;
  const bool rebuild = rng_.uniform01() < kRebuildChance;
  const long most =
      std::max(kMinRemoval, std::lround(settings_.removal_share * static_cast<double>(t.size())));
  const std::vector<char> removed = destroy(
      rebuild ? kRandom : op, t, rebuild ? t.size() : static_cast<std::size_t>(rng_.uniformInt(1, most)));
  polish(t, rebuild ? 3.0 * settings_.noise : settings_.noise, rebuild ? nullptr : &removed);
  if (rng_.uniform01() < kShortenChance) {
    shorten(t, kShortenTrials);
    repair(t, 0.0);
  }
  fit(t);
  const double f = objective(t), f_now = objective(current_);
  const bool best = f > objective(best_) + 1e-12;
  const bool accept = f >= f_now || rng_.uniform01() < std::exp((f - f_now) / std::max(1e-12, temperature()));
  if (accept) {
    weights_.credit(op, best ? Weights::Move::Best : f > f_now ? Weights::Move::Better : Weights::Move::Accepted);
    current_ = t;
    consider(t);
  }
  weights_.endIteration(iteration_);
}

}  // namespace pdm
