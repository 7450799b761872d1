// SPDX-License-Identifier: GPL-3.0-or-later
// How low can a certificate on these leg bounds go? (docs/planning.md section 17, reported, never asserted.)
// The certificate's relaxation is itself an orienteering problem: routes whose cost, the sum of the
// certificate's leg bounds (on the heading-sector graph: the cheapest chain of sector copies through the
// route's places), fits the certificate's budget. Any such route's reward is a lower bound on the
// relaxation's integer optimum, so no branch and bound on this relaxation can prove a smaller bound than
// it. A seeded local search (greedy insertion by reward per unit of cost, then ruin and recreate: a stretch
// or random places out, those kept out of the first refill, 2-opt and relocation, refill; annealed
// acceptance) looks for such routes on preflight-<range(0)>wp-s1 with range(1) heading sectors (0:
// heading-free), for range(2) iterations (run to run the same: the search is seeded and counts iterations,
// not seconds). One iteration each: `--benchmark_filter` picks the cases.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "mission/heading_sector_costs.h"
#include "mission/leg_cost_matrix.h"
#include "planning/flight_model_factory.h"
#include "preflight_case.h"

namespace pdm {
namespace {

constexpr double kNoCost = std::numeric_limits<double>::infinity();

// The relaxation's cost of a route (candidate ids, home after them), joules.
class RelaxedRouteCost {
 public:
  RelaxedRouteCost(const ReplanningProblem& p, const FlightModel& model, int sectors)
      : legs_(model.certificateLegCosts()), home_(p.terminals.front()) {
    if (sectors > 0) h_ = model.headingSectorCosts(sectors, 2);
    if (!h_) return;
    const auto slot = [](const std::vector<int>& v, int id) {
      return static_cast<std::size_t>(std::find(v.begin(), v.end(), id) - v.begin());
    };
    int top = home_;
    for (int id : p.candidates) top = std::max(top, id);
    from_.assign(static_cast<std::size_t>(top) + 1, 0);
    to_.assign(from_.size(), 0);
    for (int id : p.candidates) {
      from_[static_cast<std::size_t>(id)] = slot(h_->from_ids, id);
      to_[static_cast<std::size_t>(id)] = slot(h_->to_ids, id);
    }
    to_[static_cast<std::size_t>(home_)] = slot(h_->to_ids, home_);
  }

  [[nodiscard]] double operator()(const std::vector<int>& route) const {
    const auto hf = [this](int a, int b) { return std::max(0.0, legs_.leg(a, b)); };
    if (route.empty()) return hf(LegCostMatrix::kStart, home_);
    if (!h_) {
      double c = hf(LegCostMatrix::kStart, route.front()) + hf(route.back(), home_);
      for (std::size_t k = 0; k + 1 < route.size(); ++k) c += hf(route[k], route[k + 1]);
      return c;
    }
    // The cheapest cost of reaching each sector copy of the current place.
    const int q = h_->sectors;
    std::vector<double> at(static_cast<std::size_t>(q), kNoCost), next(at.size());
    const auto arrive = [q](const HeadingSectorCosts::Leg& leg, double cost, std::vector<double>& into) {
      for (int t = 0; t < leg.count; ++t) {
        double& slot = into[static_cast<std::size_t>((leg.first + t) % q)];
        slot = std::min(slot, cost);
      }
    };
    const HeadingSectorCosts::Leg& first = h_->from_start[to_[static_cast<std::size_t>(route.front())]];
    arrive(first, std::max(hf(LegCostMatrix::kStart, route.front()), first.cost), at);
    for (std::size_t k = 0; k < route.size(); ++k) {
      const int to = k + 1 < route.size() ? route[k + 1] : home_;
      std::fill(next.begin(), next.end(), kNoCost);
      double home_cost = kNoCost;
      for (int s = 0; s < q; ++s) {
        if (!std::isfinite(at[static_cast<std::size_t>(s)])) continue;
        const HeadingSectorCosts::Leg& leg =
            h_->leg(from_[static_cast<std::size_t>(route[k])], s, to_[static_cast<std::size_t>(to)]);
        if (!std::isfinite(leg.cost)) continue;
        const double c = at[static_cast<std::size_t>(s)] + std::max(hf(route[k], to), leg.cost);
        if (to == home_)
          home_cost = std::min(home_cost, c);
        else
          arrive(leg, c, next);
      }
      if (to == home_) return home_cost;
      at.swap(next);
    }
    return kNoCost;
  }

 private:
  LegCostMatrix legs_;
  int home_;
  std::optional<HeadingSectorCosts> h_;
  std::vector<std::size_t> from_, to_;  // by waypoint id: its slot in h_'s from_ids / to_ids
};

struct RelaxationSearch {
  const ReplanningProblem& p;
  const RelaxedRouteCost& cost;
  double budget;
  std::mt19937_64 rng{1};

  [[nodiscard]] double reward(const std::vector<int>& route) const {
    double r = p.start.reward;
    for (int id : route) r += p.waypoint(id).reward;
    return r;
  }
  [[nodiscard]] static bool has(const std::vector<int>& v, int id) {
    return std::find(v.begin(), v.end(), id) != v.end();
  }
  // Inserts, best reward per joule added first (times 1 + noise x U(0, 1)), until nothing fits.
  void fill(std::vector<int>& route, const std::vector<int>& kept_out, double noise) {
    for (;;) {
      const double c0 = cost(route);
      double best = -1.0;
      int best_id = -1;
      std::size_t best_pos = 0;
      for (int id : p.candidates) {
        if (has(route, id) || has(kept_out, id)) continue;
        for (std::size_t pos = 0; pos <= route.size(); ++pos) {
          route.insert(route.begin() + static_cast<long>(pos), id);
          const double c = cost(route);
          route.erase(route.begin() + static_cast<long>(pos));
          if (!(c <= budget)) continue;
          const double score = p.waypoint(id).reward / std::max(1.0, c - c0) *
                               (1.0 + noise * std::uniform_real_distribution<>(0.0, 1.0)(rng));
          if (score > best) {
            best = score;
            best_id = id;
            best_pos = pos;
          }
        }
      }
      if (best_id < 0) return;
      route.insert(route.begin() + static_cast<long>(best_pos), best_id);
    }
  }
  // 2-opt and relocation while either lowers the cost.
  void shorten(std::vector<int>& route) const {
    double c = cost(route);
    for (bool better = true; better;) {
      better = false;
      for (std::size_t a = 0; a + 1 < route.size(); ++a)
        for (std::size_t b = a + 1; b < route.size(); ++b) {
          std::reverse(route.begin() + static_cast<long>(a), route.begin() + static_cast<long>(b) + 1);
          const double c2 = cost(route);
          if (c2 < c - 1e-6) {
            c = c2;
            better = true;
          } else {
            std::reverse(route.begin() + static_cast<long>(a), route.begin() + static_cast<long>(b) + 1);
          }
        }
      for (std::size_t a = 0; a < route.size(); ++a) {
        const int id = route[a];
        route.erase(route.begin() + static_cast<long>(a));
        std::size_t best_pos = a;
        double best = c;
        for (std::size_t pos = 0; pos <= route.size(); ++pos) {
          route.insert(route.begin() + static_cast<long>(pos), id);
          const double c2 = cost(route);
          route.erase(route.begin() + static_cast<long>(pos));
          if (c2 < best - 1e-6) {
            best = c2;
            best_pos = pos;
          }
        }
        route.insert(route.begin() + static_cast<long>(best_pos), id);
        if (best_pos != a) {
          c = best;
          better = true;
        }
      }
    }
  }
  std::vector<int> run(long iterations) {
    std::vector<int> current;
    fill(current, {}, 0.0);
    std::vector<int> best = current;
    double current_r = reward(current), best_r = current_r, temperature = 30.0;
    for (long it = 1; it <= iterations && !current.empty(); ++it) {
      std::vector<int> next = current;
      const std::size_t out = 1 + rng() % 6;
      if (rng() % 2) {
        const std::size_t at = rng() % next.size();
        for (std::size_t k = 0; k < out && at < next.size(); ++k)
          next.erase(next.begin() + static_cast<long>(at));
      } else {
        for (std::size_t k = 0; k < out && !next.empty(); ++k)
          next.erase(next.begin() + static_cast<long>(rng() % next.size()));
      }
      std::vector<int> kept_out;
      for (int id : current)
        if (!has(next, id)) kept_out.push_back(id);
      const double noise = rng() % 2 ? 0.0 : 0.5;
      shorten(next);
      fill(next, kept_out, noise);
      fill(next, {}, noise);
      const double r = reward(next);
      if (r >= current_r ||
          std::uniform_real_distribution<>(0.0, 1.0)(rng) < std::exp((r - current_r) / temperature)) {
        current = std::move(next);
        current_r = r;
      }
      if (current_r > best_r) {
        best = current;
        best_r = current_r;
      }
      temperature = std::max(3.0, temperature * 0.9995);
      if (it % 2000 == 0) {  // back to the best now and then
        current = best;
        current_r = best_r;
      }
    }
    return best;
  }
};

void BM_RelaxationSearch(benchmark::State& state) {
  double best_known = 0.0;
  const auto problem = bench::preflightProblem(state, best_known);
  if (!problem) return;
  const auto model = makeFlightModel(problem);
  for (auto _ : state) {
    const RelaxedRouteCost cost(*problem, *model, static_cast<int>(state.range(1)));
    const double budget = model->certificateBudget(problem->start);
    RelaxationSearch search{*problem, cost, budget};
    const std::vector<int> best = search.run(state.range(2));
    state.counters["relaxed_reward"] = search.reward(best);
    state.counters["relaxed_cost_share"] = cost(best) / budget;
  }
  // No certificate on this relaxation proves less than this above the best known.
  state.counters["least_provable_gap_pct"] =
      100.0 * (state.counters["relaxed_reward"] - best_known) / best_known;
}
// The iterations: what the search needed to stop improving on each (a heading-free one is cheap).
BENCHMARK(BM_RelaxationSearch)
    ->Args({100, 0, 200000})
    ->Args({100, 4, 20000})
    ->Args({100, 8, 5000})
    ->Args({200, 0, 200000})
    ->Args({200, 8, 5000})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace pdm
