// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/sampled_bounds.h"

#include <algorithm>
#include <functional>
#include <limits>

#include "parallel/worker_pool.h"
#include "planning/flight_model_factory.h"

namespace pdm {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

// The k-th largest (1-based) of values; -inf when there are fewer than k.
double kthLargest(std::vector<double>& values, int k) {
  if (k <= 0) return std::numeric_limits<double>::infinity();
  if (static_cast<int>(values.size()) < k) return kNone;
  std::nth_element(values.begin(), values.begin() + (k - 1), values.end(), std::greater<>());
  return values[static_cast<std::size_t>(k - 1)];
}

}  // namespace

SampledBounds::SampledBounds(std::shared_ptr<const ReplanningProblem> problem, const BoundOptions& options) {
  if (!problem->chance || problem->chance->samples.empty()) {
    bounds_.push_back(makeFlightModel(problem)->makeBounds(options));
    return;
  }
  const auto& samples = problem->chance->samples;
  bounds_.resize(samples.size());
  needed_ = static_cast<int>(samples.size()) - problem->chance->allowed;
  pool_ = std::make_unique<WorkerPool>(problem->chance->threads);
  // Off the reference path the first legs are bounded from the node's point: the plan of each first leg in
  // each sample's wind was half of beam's time, and the looser bound costs fewer legs than it saves.
  BoundOptions per_sample;
  per_sample.point_first_legs = !problem->chance->reference;
  pool_->parallelFor(samples.size(), [&](std::size_t i) {
    bounds_[i] = makeFlightModel(samples[i])->makeBounds(per_sample);
  });
  if (problem->chance->reference) pool_.reset();
}

NodeBounds SampledBounds::evaluate(const Evaluation& node, const std::vector<int>& unvisited,
                                   double cutoff) const {
  if (!node.sample_ends) return bounds_.front()->evaluate(*node.end, unvisited, cutoff);
  const SampleEnds& ends = *node.sample_ends;
  std::vector<std::size_t> alive;
  for (std::size_t i = 0; i < ends.states.size() && i < bounds_.size(); ++i)
    if (!ends.failed[i]) alive.push_back(i);
  std::vector<NodeBounds> per(alive.size());
  auto bound = [&](std::size_t j) {
    per[j] = bounds_[alive[j]]->evaluate(*ends.states[alive[j]], unvisited, cutoff);
  };
  std::unique_lock lock(pool_mutex_, std::try_to_lock);
  if (pool_ && lock.owns_lock()) {
    pool_->parallelFor(alive.size(), bound);
  } else {
    for (std::size_t j = 0; j < alive.size(); ++j) bound(j);
  }
  NodeBounds out;
  out.child_bound.assign(unvisited.size(), kNone);
  std::vector<double> v;
  for (const auto& b : per) v.push_back(b.upper_bound);
  out.upper_bound = kthLargest(v, needed_);
  const auto reachable =
      std::count_if(per.begin(), per.end(), [](const auto& b) { return b.home_reachable; });
  out.home_reachable = reachable >= needed_;
  const std::size_t terminals = per.empty() ? 0 : per.front().terminal_reachable.size();
  for (std::size_t t = 0; t < terminals; ++t) {
    const auto n =
        std::count_if(per.begin(), per.end(), [t](const auto& b) { return b.terminal_reachable[t]; });
    out.terminal_reachable.push_back(n >= needed_);
  }
  for (std::size_t c = 0; c < unvisited.size(); ++c) {
    v.clear();
    for (const auto& b : per) v.push_back(b.child_bound[c]);
    out.child_bound[c] = kthLargest(v, needed_);
  }
  return out;
}

}  // namespace pdm
