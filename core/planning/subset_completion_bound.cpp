// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/subset_completion_bound.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A set of left-out items (positions in the item list sorted by reward), for the best-first enumeration of
// subsets by increasing sum: each set has one parent (drop its largest item, or move it one place down).
struct LeftOut {
  double reward;
  std::uint32_t items;  // bit t: item t left out
  int last;             // the largest item in it
  bool operator>(const LeftOut& o) const { return reward != o.reward ? reward > o.reward : items > o.items; }
};

}  // namespace

SubsetCompletionBound::SubsetCompletionBound(const SectorCompletionTable& table,
                                             const BatteryEnergyBudget& budget, const BatteryModel& battery,
                                             std::vector<double> rewards)
    : table_(&table), budget_(&budget), battery_(&battery), rewards_(std::move(rewards)) {
  for (double r : rewards_)
    if (r != std::round(r) || std::abs(r) > 1e9) whole_rewards_ = false;
}

double SubsetCompletionBound::marginAfter(double budget, double energy) const {
  const double q = budget_->chargeWithEnergyAbove(std::max(0.0, budget - energy));
  return std::clamp(battery_->soc(q), 0.0, 1.0);
}

SubsetCompletionBound::Result SubsetCompletionBound::viaFirst(std::uint32_t open, std::size_t first,
                                                              double first_energy,
                                                              const HeadingInterval& arrival, double budget,
                                                              double at_least) const {
  Result out;
  if (!(first_energy <= budget)) return out;
  // The other open candidates, least rewarding first.
  std::vector<std::size_t> items;
  double total = 0.0;
  for (std::size_t i = 0; i < rewards_.size(); ++i) {
    if (i == first || !(open >> i & 1u)) continue;
    items.push_back(i);
    total += rewards_[i];
  }
  std::stable_sort(items.begin(), items.end(),
                   [&](std::size_t a, std::size_t b) { return rewards_[a] < rewards_[b]; });
  const std::uint32_t rest = open & ~(std::uint32_t{1} << first);
  auto visited = [&](std::uint32_t left_out) {
    std::uint32_t set = rest;
    for (std::size_t t = 0; t < items.size(); ++t)
      if (left_out >> t & 1u) set &= ~(std::uint32_t{1} << items[t]);
    return set;
  };
  auto sum = [&](std::uint32_t left_out) {  // in one fixed order, so equal sets give equal sums
    double s = 0.0;
    for (std::size_t t = 0; t < items.size(); ++t)
      if (left_out >> t & 1u) s += rewards_[items[t]];
    return s;
  };
  const double rounding = whole_rewards_ ? 0.0 : 1e-9 * std::max(1.0, total);

  std::priority_queue<LeftOut, std::vector<LeftOut>, std::greater<>> queue;
  queue.push({0.0, 0u, -1});
  bool found = false;
  double found_at = 0.0;
  for (int tried = 0; !queue.empty(); ++tried) {
    const LeftOut cur = queue.top();
    if (found && cur.reward != found_at) break;  // past the best reward level: its margin is complete
    if (!found && rewards_[first] + total - cur.reward + rounding < at_least) {
      out.reward = std::nextafter(at_least, -kInf);  // nothing worth at_least fits
      out.below = true;
      return out;
    }
    if (!found && tried >= kMaxSetsTried) {
      out.reward = rewards_[first] + total - cur.reward + rounding;  // every set worth more does not fit
      return out;
    }
    queue.pop();
    const double energy = first_energy + table_->completion(visited(cur.items), first, arrival);
    if (energy <= budget) {
      if (!found) {
        found = true;
        found_at = cur.reward;
        out.reward = rewards_[first] + total - cur.reward + rounding;
        out.margin = -kInf;
      }
      out.margin = std::max(out.margin, marginAfter(budget, energy));
    }
    const int next = cur.last + 1;
    if (next < static_cast<int>(items.size())) {
      const std::uint32_t bit = std::uint32_t{1} << next;
      queue.push({sum(cur.items | bit), cur.items | bit, next});
      if (cur.last >= 0) {
        const std::uint32_t moved = (cur.items & ~(std::uint32_t{1} << cur.last)) | bit;
        queue.push({sum(moved), moved, next});
      }
    }
  }
  if (!whole_rewards_ && found) out.margin = kInf;  // a tie cannot be told from rounding
  return out;
}

}  // namespace pdm
