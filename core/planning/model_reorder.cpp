// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/model_reorder.h"

#include <algorithm>
#include <utility>

namespace pdm {
namespace {

// Reorderings the model must find at least this much cheaper (share of the route's energy) to be made.
constexpr double kReorderGain = 0.002;
// Reorderings priced by the energy model per call (the cheapest by the heading-free leg bounds).
constexpr std::size_t kReorderPriced = 10;

// The route's energy by the heading-free leg bounds, from the start to the terminal.
double staticEnergy(const LegCostMatrix& legs, const std::vector<int>& body, int terminal_id) {
  double e = 0.0;
  int from = LegCostMatrix::kStart;
  for (int id : body) {
    e += legs.leg(from, id);
    from = id;
  }
  return e + legs.leg(from, terminal_id);
}

}  // namespace

bool reorderOnModel(PlannedRoute& plan, const LegCostMatrix& legs, int terminal_id) {
  const std::vector<int> body = plan.body();
  const std::size_t n = body.size();
  const double now = staticEnergy(legs, body, terminal_id);
  std::vector<std::pair<double, std::vector<int>>> moves;
  for (std::size_t len = 1; len <= 3 && len < n; ++len)
    for (std::size_t from = 0; from + len <= n; ++from)
      for (std::size_t to = 0; to + len <= n; ++to) {
        if (to == from) continue;
        std::vector<int> rest = body;
        const std::vector<int> seg(rest.begin() + static_cast<long>(from),
                                   rest.begin() + static_cast<long>(from + len));
        rest.erase(rest.begin() + static_cast<long>(from), rest.begin() + static_cast<long>(from + len));
        rest.insert(rest.begin() + static_cast<long>(to), seg.begin(), seg.end());
        const double t = staticEnergy(legs, rest, terminal_id);
        if (t < now) moves.emplace_back(t, std::move(rest));
      }
  for (std::size_t i = 0; i + 2 < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      std::vector<int> rev = body;
      std::reverse(rev.begin() + static_cast<long>(i), rev.begin() + static_cast<long>(j + 1));
      const double t = staticEnergy(legs, rev, terminal_id);
      if (t < now) moves.emplace_back(t, std::move(rev));
    }
  const std::size_t priced = std::min(kReorderPriced, moves.size());
  std::partial_sort(moves.begin(), moves.begin() + static_cast<long>(priced), moves.end(),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
  double best_energy = plan.energy() * (1.0 - kReorderGain);
  const std::vector<int>* pick = nullptr;
  PlannedRoute trial = plan;
  for (std::size_t k = 0; k < priced; ++k) {
    trial.set(moves[k].second);
    if (trial.flyable() && trial.energy() < best_energy) {
      best_energy = trial.energy();
      pick = &moves[k].second;
    }
  }
  if (!pick) return false;
  plan.set(*pick);
  return true;
}

}  // namespace pdm
