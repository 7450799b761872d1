// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The planners' black box under uncertainty (docs/uncertainty.md section 5): a path is evaluated on every
// sample of the problem's chance constraint, each with its own prefix cache (a RouteEvaluator per sample), in
// parallel on the core's worker pool; the result is feasible when at most `allowed` samples fail. Without a
// chance constraint it is exactly the problem's RouteEvaluator (one sample, none allowed to fail), so the
// deterministic planners keep every figure. Counts calls as the planner sees them (one per path) and legs
// over all samples. Thread-safe like RouteEvaluator.
#include <memory>
#include <mutex>
#include <unordered_set>
#include <vector>

#include "mission/route_evaluator.h"
#include "parallel/worker_pool.h"
#include "sim/route_hash.h"

namespace pdm {

class SampledEvaluator {
 public:
  explicit SampledEvaluator(std::shared_ptr<const ReplanningProblem> problem);

  Evaluation evaluate(const std::vector<int>& path);
  Evaluation evaluatePrefix(const std::vector<int>& prefix);
  // One sample alone (the PF's stochastic mode simulates each step on a drawn sample); counted as a call.
  Evaluation evaluateSample(std::size_t sample, const std::vector<int>& path);

  [[nodiscard]] EvaluationCounters counters() const;
  void resetCounters();
  [[nodiscard]] std::size_t samples() const { return evaluators_.size(); }
  [[nodiscard]] int allowed() const { return allowed_; }
  [[nodiscard]] bool sampled() const { return sampled_; }
  [[nodiscard]] const ReplanningProblem& problem() const { return *problem_; }
  // The rung of the model ladder of the nominal problem (what heuristics price moves with).
  [[nodiscard]] const FlightModel& model() const { return *model_; }
  [[nodiscard]] const std::shared_ptr<const ReplanningProblem>& sampleProblem(std::size_t i) const {
    return sample_problems_[i];
  }

 private:
  Evaluation aggregate(std::vector<Evaluation>& per_sample, bool ends_home) const;
  void count(const std::vector<int>& path);

  std::shared_ptr<const ReplanningProblem> problem_;
  std::shared_ptr<const FlightModel> model_;
  std::vector<std::shared_ptr<const ReplanningProblem>> sample_problems_;
  std::vector<std::unique_ptr<RouteEvaluator>> evaluators_;
  int allowed_ = 0;
  bool sampled_ = false;
  std::unique_ptr<WorkerPool> pool_;

  mutable std::mutex mutex_;
  long calls_ = 0, calls_unique_ = 0;
  std::unordered_set<std::vector<int>, RouteHash> seen_;
};

}  // namespace pdm
