// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/sampled_evaluator.h"

#include <algorithm>
#include <limits>

#include "planning/flight_model_factory.h"

namespace pdm {

SampledEvaluator::SampledEvaluator(std::shared_ptr<const ReplanningProblem> problem)
    : problem_(std::move(problem)) {
  if (problem_->chance && !problem_->chance->samples.empty()) {
    sampled_ = true;
    sample_problems_ = problem_->chance->samples;
    allowed_ = problem_->chance->allowed;
    pool_ = std::make_unique<WorkerPool>(problem_->chance->threads);
  } else {
    sample_problems_ = {problem_};
  }
  for (const auto& p : sample_problems_) evaluators_.push_back(std::make_unique<RouteEvaluator>(p));
  model_ = sampled_ ? makeFlightModel(problem_) : evaluators_.front()->sharedModel();
}

void SampledEvaluator::count(const std::vector<int>& path) {
  std::lock_guard lock(mutex_);
  ++calls_;
  if (seen_.insert(path).second) ++calls_unique_;
}

Evaluation SampledEvaluator::evaluate(const std::vector<int>& path) {
  if (!sampled_) return evaluators_.front()->evaluate(path);
  count(path);
  std::vector<Evaluation> per(evaluators_.size());
  pool_->parallelFor(per.size(), [&](std::size_t i) { per[i] = evaluators_[i]->evaluate(path); });
  return aggregate(per, !path.empty() && problem_->isTerminal(path.back()));
}

Evaluation SampledEvaluator::evaluatePrefix(const std::vector<int>& prefix) {
  if (!sampled_) return evaluators_.front()->evaluatePrefix(prefix);
  std::vector<Evaluation> per(evaluators_.size());
  pool_->parallelFor(per.size(), [&](std::size_t i) { per[i] = evaluators_[i]->evaluatePrefix(prefix); });
  return aggregate(per, true);
}

Evaluation SampledEvaluator::evaluateSample(std::size_t sample, const std::vector<int>& path) {
  if (!sampled_) return evaluators_.front()->evaluate(path);
  count(path);
  return evaluators_.at(sample)->evaluate(path);
}

Evaluation SampledEvaluator::aggregate(std::vector<Evaluation>& per, bool ends_home) const {
  (void)ends_home;  // each sample's evaluation already fails a path that does not end at home
  Evaluation e;
  const std::size_t k = per.size();
  e.samples = static_cast<int>(k);
  auto ends = std::make_shared<SampleEnds>();
  std::vector<double> alive_minima;
  double energy = 0.0, health = 0.0, e_cost = 0.0, h_cost = 0.0;
  double margin = std::numeric_limits<double>::infinity();
  int home = 0;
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
    ++home;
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
  if (home > 0) {
    e.energy_index_end = energy / home;
    e.health_index_end = health / home;
    e.energy_cost = e_cost / home;
    e.health_cost = h_cost / home;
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
  // A feasible completion gets home on at least K - allowed samples, all alive now; its margin is at most
  // the smallest of theirs, hence at most the (allowed - failures + 1)-th smallest running minimum.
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
    c.legs_uncached += s.legs_uncached;
    c.integrator_steps += s.integrator_steps;
  }
  std::lock_guard lock(mutex_);
  c.calls = calls_;
  c.calls_unique = calls_unique_;
  return c;
}

void SampledEvaluator::resetCounters() {
  for (auto& ev : evaluators_) ev->resetCounters();
  std::lock_guard lock(mutex_);
  calls_ = calls_unique_ = 0;
  seen_.clear();
}

}  // namespace pdm
