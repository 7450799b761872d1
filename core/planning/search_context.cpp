// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/search_context.h"

#include <algorithm>

#include "model/vehicle_model.h"

namespace pdm {
namespace {

RouteScore score(const Candidate& c) { return {c.reward, c.failures, c.margin}; }

}  // namespace

SearchContext::SearchContext(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                             ProgressSink* progress, std::string planner, TieRule tie_rule,
                             std::size_t max_candidates)
    : problem_(problem),
      evaluator_(problem),
      stop_(stop),
      progress_(progress),
      planner_(std::move(planner)),
      tie_rule_(tie_rule),
      max_candidates_(max_candidates),
      started_(std::chrono::steady_clock::now()),
      last_report_(started_ - std::chrono::seconds(1)) {}   // the first report goes out at once

const SampledBounds& SearchContext::bounds() {
  if (!bounds_) bounds_ = std::make_unique<SampledBounds>(problem_);
  return *bounds_;
}

double SearchContext::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

Candidate SearchContext::candidateFor(const std::vector<int>& path, const Evaluation& e) const {
  Candidate c;
  c.route = path;
  c.feasible = e.feasible;
  c.failure = e.failure;
  c.failure_time_s = e.failure_time_s;
  c.reward = e.reward;
  c.energy_cost = e.energy_cost;
  c.health_cost = e.health_cost;
  c.energy_index_end = e.energy_index_end;
  c.health_index_end = e.health_index_end;
  c.max_motor_temp_c = e.end ? e.end->max_motor_temp_k - kCelsiusToKelvin : 0.0;
  c.duration_s = e.end ? e.end->t_s : 0.0;
  c.margin = e.margin;
  c.samples = e.samples;
  c.failures = e.failures;
  return c;
}

Evaluation SearchContext::evaluate(const std::vector<int>& path) {
  Evaluation e = evaluator_.evaluate(path, SampledEvaluator::Need::Verdict);
  offer(path, e);
  return e;
}

bool SearchContext::betterCompletion(const Evaluation& a, const Evaluation& b) {
  if (a.feasible != b.feasible) return a.feasible;
  return scoreBetter({a.reward, a.failures, a.margin}, {b.reward, b.failures, b.margin}, TieRule::Margin);
}

Evaluation SearchContext::evaluateCompletions(const std::vector<int>& prefix, std::vector<int>* route) {
  std::vector<int> test = prefix;
  test.push_back(terminals().front());
  Evaluation best = evaluate(test);
  if (route) *route = test;
  for (std::size_t t = 1; t < terminals().size(); ++t) {
    test.back() = terminals()[t];
    Evaluation e = evaluate(test);
    if (betterCompletion(e, best)) {
      best = std::move(e);
      if (route) *route = test;
    }
  }
  return best;
}

void SearchContext::offer(const std::vector<int>& path, const Evaluation& e) {
  if (!e.feasible) return;
  std::lock_guard lock(mutex_);
  Candidate c = candidateFor(path, e);
  if (!has_solution_ || scoreBetter(score(c), score(best_), tie_rule_)) {
    const bool rises = !has_solution_ || c.reward > best_.reward;
    has_solution_ = true;
    best_ = c;
    if (rises) {
      const EvaluationCounters counters = evaluator_.counters();
      history_.push_back({counters.calls, counters.legs, elapsed(), e.reward});
    }
  }
  // Ranked candidates: distinct routes, best first by reward, failures and margin.
  if (std::any_of(candidates_.begin(), candidates_.end(), [&](const Candidate& k) { return k.route == path; })) return;
  auto better = [](const Candidate& a, const Candidate& b) {
    return scoreBetter(score(a), score(b), TieRule::Margin);
  };
  if (candidates_.size() >= max_candidates_ && !better(c, candidates_.back())) return;
  candidates_.insert(std::upper_bound(candidates_.begin(), candidates_.end(), c, better), c);
  if (candidates_.size() > max_candidates_) candidates_.pop_back();
}

bool SearchContext::shouldStop() {
  if (!stopped_ && stop_.shouldStop(evaluator_.counters())) stopped_ = true;
  return stopped_;
}

void SearchContext::reportProgress(long iteration, double fraction, bool force) {
  if (!progress_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_report_ < std::chrono::milliseconds(100)) return;
  last_report_ = now;
  ProgressReport r;
  r.iteration = iteration;
  const EvaluationCounters c = evaluator_.counters();
  r.calls = c.calls;
  r.legs = c.legs;
  r.elapsed_s = elapsed();
  r.fraction = fraction;
  {
    std::lock_guard lock(mutex_);
    r.has_solution = has_solution_;
    r.best_reward = best_.reward;
    r.best_route = best_.route;
  }
  progress_->report(r);
  if (stop_.stopRequested()) stopped_ = true;  // the sink's owner may have asked (a Cancel)
}

bool SearchContext::mayImprove(double reward_ub, double margin_ub, int failures_lb) const {
  std::lock_guard lock(mutex_);
  return !has_solution_ || scoreMayBeat(reward_ub, failures_lb, margin_ub, score(best_), tie_rule_);
}

bool SearchContext::hasSolution() const {
  std::lock_guard lock(mutex_);
  return has_solution_;
}

double SearchContext::bestReward() const {
  std::lock_guard lock(mutex_);
  return best_.reward;
}

std::vector<int> SearchContext::bestRoute() const {
  std::lock_guard lock(mutex_);
  return best_.route;
}

PlanResult SearchContext::finish(bool proven_optimal, long iterations) {
  reportProgress(iterations, 1.0, true);
  PlanResult r;
  r.planner = planner_;
  r.tie_rule = tie_rule_;
  std::lock_guard lock(mutex_);
  r.has_solution = has_solution_;
  if (stopped_) {
    r.status = PlanStatus::Stopped;
  } else if (!has_solution_) {
    r.status = PlanStatus::Infeasible;
  } else {
    r.status = proven_optimal ? PlanStatus::Optimal : PlanStatus::Feasible;
  }
  if (has_solution_) {
    r.best = best_;
    r.best_route = best_.route;
    r.best_reward = best_.reward;
  }
  r.candidates = candidates_;
  r.counters = evaluator_.counters();
  r.iterations = iterations;
  r.wall_s = elapsed();
  r.history = history_;
  return r;
}

}  // namespace pdm
