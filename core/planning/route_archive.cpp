// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/route_archive.h"

#include <algorithm>

#include "sim/state_indices.h"

namespace pdm {
namespace {

// A start index of zero leaves no share to measure; this keeps the ratio finite.
constexpr double kMinIndex = 1e-6;

}  // namespace

RouteArchive::RouteArchive(SearchContext& ctx)
    : ctx_(ctx),
      start_energy_index_(std::max(kMinIndex, energyIndex(*ctx.problem().model, ctx.problem().start))),
      start_health_index_(std::max(kMinIndex, healthIndex(*ctx.problem().model, ctx.problem().start))) {}

double RouteArchive::margin(const VehicleState& s) const {
  const VehicleModel& model = *ctx_.problem().model;
  return std::min(energyIndex(model, s) / start_energy_index_, healthIndex(model, s) / start_health_index_);
}

const Evaluation* RouteArchive::evaluate(const std::vector<int>& route) {
  if (auto it = memo_.find(route); it != memo_.end()) return &it->second;
  if (ctx_.shouldStop()) return nullptr;
  const auto [it, inserted] = memo_.emplace(route, ctx_.evaluate(route));
  const Evaluation& e = it->second;
  if (e.feasible) feasible_.push_back({route, e.reward, margin(e)});
  return &e;
}

const Evaluation* RouteArchive::evaluateCompletions(const std::vector<int>& body, std::vector<int>* route) {
  const Evaluation* best = nullptr;
  std::vector<int> test = body;
  test.push_back(0);
  for (int t : ctx_.terminals()) {
    test.back() = t;
    const Evaluation* e = evaluate(test);
    if (!e) return nullptr;
    if (!best || SearchContext::betterCompletion(*e, *best)) {
      best = e;
      if (route) *route = test;
    }
  }
  return best;
}

bool RouteArchive::evaluatePrefix(const std::vector<int>& prefix, Evaluation& out) {
  if (ctx_.shouldStop()) return false;
  out = ctx_.evaluatePrefix(prefix);
  return true;
}

std::vector<RouteArchive::Entry> RouteArchive::best(std::size_t count) const {
  std::vector<Entry> ranked = feasible_;
  std::stable_sort(ranked.begin(), ranked.end(), [](const Entry& a, const Entry& b) {
    return a.reward != b.reward ? a.reward > b.reward : a.margin > b.margin;
  });
  if (ranked.size() > count) ranked.resize(count);
  return ranked;
}

}  // namespace pdm
