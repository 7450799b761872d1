// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/sampled_evaluator.h"

#include <algorithm>
#include <limits>

#include "planning/flight_model_factory.h"

namespace pdm {

namespace {

// The first round of a rejection is one more than the failures that would reject the path, and a few to
// spare; then each round doubles. Fixed sizes, so the samples flown never depend on the thread count.
constexpr std::size_t kSpareInFirstRound = 3;

}  // namespace

SampledEvaluator::SampledEvaluator(std::shared_ptr<const ReplanningProblem> problem)
    : problem_(std::move(problem)) {
  if (problem_->chance && !problem_->chance->samples.empty()) {
    sampled_ = true;
    sample_problems_ = problem_->chance->samples;
    allowed_ = problem_->chance->allowed;
    reject_early_ = !problem_->chance->reference;
    pool_ = std::make_unique<WorkerPool>(problem_->chance->threads);
  } else {
    sample_problems_ = {problem_};
  }
  for (const auto& p : sample_problems_) evaluators_.push_back(std::make_unique<RouteEvaluator>(p));
  model_ = sampled_ ? makeFlightModel(problem_) : evaluators_.front()->sharedModel();
  failed_.assign(evaluators_.size(), 0);
}

void SampledEvaluator::count(const std::vector<int>& path, std::size_t samples) {
  std::lock_guard lock(mutex_);
  ++calls_;
  legs_uncached_ += static_cast<long>(samples * path.size());
  if (seen_.insert(path).second) ++calls_unique_;
}

Evaluation SampledEvaluator::evaluate(const std::vector<int>& path, Need need) {
  if (!sampled_) return evaluators_.front()->evaluate(path);
  count(path, evaluators_.size());
  return run(path, false, need);
}

Evaluation SampledEvaluator::evaluatePrefix(const std::vector<int>& prefix, Need need) {
  if (!sampled_) return evaluators_.front()->evaluatePrefix(prefix);
  return run(prefix, true, need);
}

Evaluation SampledEvaluator::evaluateSample(std::size_t sample, const std::vector<int>& path) {
  if (!sampled_) return evaluators_.front()->evaluate(path);
  count(path, 1);
  return evaluators_.at(sample)->evaluate(path);
}

std::vector<std::size_t> SampledEvaluator::rejectionOrder(const std::vector<bool>& done) const {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < done.size(); ++i)
    if (!done[i]) order.push_back(i);
  std::lock_guard lock(mutex_);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return failed_[a] > failed_[b]; });
  return order;
}

void SampledEvaluator::noteFailures(const std::vector<Evaluation>& per, const std::vector<bool>& flown) {
  std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < per.size(); ++i)
    if (flown[i] && !per[i].feasible) ++failed_[i];
}

Evaluation SampledEvaluator::run(const std::vector<int>& path, bool prefix, Need need) {
  const std::size_t k = evaluators_.size();
  std::vector<Evaluation> per(k);
  auto fly = [&](std::size_t i) {
    per[i] = prefix ? evaluators_[i]->evaluatePrefix(path) : evaluators_[i]->evaluate(path);
  };
  std::vector<bool> flown(k, false);
  if (need == Need::Everything || !reject_early_) {
    pool_->parallelFor(k, fly);
    flown.assign(k, true);
    noteFailures(per, flown);
    return aggregate(per);
  }
  // The samples the cache already knows to fail cost nothing; then rounds, most often failed first.
  int failures = 0;
  for (std::size_t i = 0; i < k; ++i) {
    if (!evaluators_[i]->knownToFail(path)) continue;
    fly(i);
    flown[i] = true;
    ++failures;
  }
  const std::vector<std::size_t> order = rejectionOrder(flown);
  std::size_t next = 0;
  std::size_t round = static_cast<std::size_t>(std::max(0, allowed_ + 1 - failures)) + kSpareInFirstRound;
  while (failures <= allowed_ && next < order.size()) {
    const std::size_t n = std::min(round, order.size() - next);
    pool_->parallelFor(n, [&](std::size_t j) { fly(order[next + j]); });
    for (std::size_t j = 0; j < n; ++j) {
      flown[order[next + j]] = true;
      if (!per[order[next + j]].feasible) ++failures;
    }
    next += n;
    round *= 2;
  }
  noteFailures(per, flown);
  if (next == order.size()) return aggregate(per);
  // Rejected: more than `allowed` failed before every sample was flown.
  Evaluation e;
  e.samples = static_cast<int>(k);
  e.failures = failures;
  e.feasible = false;
  e.margin_bound = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < k; ++i) {
    if (!flown[i] || per[i].feasible) continue;
    e.failure = per[i].failure;
    e.failure_time_s = per[i].failure_time_s;
    e.end = per[i].end;
    e.reward = per[i].reward;
    e.margin = per[i].margin;
    break;
  }
  return e;
}

Evaluation SampledEvaluator::aggregate(std::vector<Evaluation>& per) const {
  // Each sample's evaluation already fails a path that does not end at a terminal (home or a rally point).
  Evaluation e;
  const std::size_t k = per.size();
  e.samples = static_cast<int>(k);
  auto ends = std::make_shared<SampleEnds>();
  std::vector<double> alive_minima;
  double energy = 0.0, health = 0.0, e_cost = 0.0, h_cost = 0.0;
  double margin = std::numeric_limits<double>::infinity();
  int ok = 0;  // samples that did not fail
  const Evaluation* first_failure = nullptr;
  for (const Evaluation& s : per) {
    ends->states.push_back(s.end);
    ends->failed.push_back(!s.feasible);
    if (!s.feasible) {
      ++e.failures;
      if (!first_failure) first_failure = &s;
      continue;
    }
    alive_minima.push_back(s.margin);
    ++ok;
    energy += s.energy_index_end;
    health += s.health_index_end;
    e_cost += s.energy_cost;
    h_cost += s.health_cost;
    margin = std::min(margin, s.margin);
    if (!e.end) {
      e.end = s.end;
      e.reward = s.reward;  // the same on every sample that flies the path: its waypoints
    }
  }
  e.feasible = e.failures <= allowed_;
  if (ok > 0) {
    e.energy_index_end = energy / ok;
    e.health_index_end = health / ok;
    e.energy_cost = e_cost / ok;
    e.health_cost = h_cost / ok;
    e.margin = margin;
  } else {
    e.end = per.front().end;
    e.reward = per.front().reward;
    e.margin = per.front().margin;
  }
  if (first_failure && !e.feasible) {
    e.failure = first_failure->failure;
    e.failure_time_s = first_failure->failure_time_s;
  }
  // A feasible completion ends at a terminal on at least K - allowed samples, all alive now; its margin is
  // at most the smallest of theirs, hence at most the (allowed - failures + 1)-th smallest running minimum.
  const int slack = allowed_ - e.failures;
  if (slack < 0 || alive_minima.empty()) {
    e.margin_bound = -std::numeric_limits<double>::infinity();
  } else {
    const auto idx =
        static_cast<std::size_t>(std::min<int>(slack, static_cast<int>(alive_minima.size()) - 1));
    std::nth_element(alive_minima.begin(), alive_minima.begin() + static_cast<long>(idx), alive_minima.end());
    e.margin_bound = alive_minima[idx];
  }
  e.sample_ends = std::move(ends);
  return e;
}

EvaluationCounters SampledEvaluator::counters() const {
  if (!sampled_) return evaluators_.front()->counters();
  EvaluationCounters c;
  for (const auto& ev : evaluators_) {
    const EvaluationCounters s = ev->counters();
    c.legs += s.legs;
    c.integrator_steps += s.integrator_steps;
  }
  std::lock_guard lock(mutex_);
  c.legs_uncached = legs_uncached_;
  c.calls = calls_;
  c.calls_unique = calls_unique_;
  return c;
}

void SampledEvaluator::resetCounters() {
  for (auto& ev : evaluators_) ev->resetCounters();
  std::lock_guard lock(mutex_);
  calls_ = calls_unique_ = legs_uncached_ = 0;
  seen_.clear();
}

}  // namespace pdm
