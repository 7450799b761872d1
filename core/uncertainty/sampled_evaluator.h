// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The planners' black box under uncertainty (docs/uncertainty.md section 5): a path is evaluated on every
// sample of the problem's chance constraint, each with its own prefix cache (a RouteEvaluator per sample), in
// parallel on the core's worker pool; the result is feasible when at most `allowed` samples fail. Without a
// chance constraint it is exactly the problem's RouteEvaluator (one sample, none allowed to fail), so the
// deterministic planners keep every figure. Counts calls as the planner sees them (one per path) and legs
// over all samples. Thread-safe like RouteEvaluator.
//
// Early rejection (Need::Verdict, docs/uncertainty.md section 5): a planner that only needs to know whether
// a path is feasible gets the samples the cache already knows to fail first (no leg), then the others in
// rounds of fixed sizes, most often failed first, and the path is rejected as soon as more than `allowed`
// have failed. A rejected path reports feasible = false, `failures` = the failures found (more than
// `allowed`, a lower bound of the full count) and the failure of the first failed sample among those flown;
// a feasible one was flown on every sample and is exactly the full evaluation. The rounds do not depend on
// the thread count, and the order of the samples only on the evaluations asked for before, so the answers
// and the legs flown are the same for any thread count (for one planner thread calling at a time).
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
  // What the caller needs of an evaluation: everything (every sample flown), or the verdict only.
  enum class Need { Everything, Verdict };

  explicit SampledEvaluator(std::shared_ptr<const ReplanningProblem> problem);

  Evaluation evaluate(const std::vector<int>& path, Need need = Need::Everything);
  Evaluation evaluatePrefix(const std::vector<int>& prefix, Need need = Need::Everything);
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
  // The worker pool of the samples (null without a chance constraint); shared with the bounds.
  [[nodiscard]] WorkerPool* pool() const { return pool_.get(); }

 private:
  Evaluation run(const std::vector<int>& path, bool prefix, Need need);
  Evaluation aggregate(std::vector<Evaluation>& per_sample) const;
  // The samples not yet flown on `path`, the most often failed first; `done` marks those decided.
  [[nodiscard]] std::vector<std::size_t> rejectionOrder(const std::vector<bool>& done) const;
  // A call of `path` on `samples` samples: what an uncached simulator would fly for it.
  void count(const std::vector<int>& path, std::size_t samples);
  void noteFailures(const std::vector<Evaluation>& per, const std::vector<bool>& flown);

  std::shared_ptr<const ReplanningProblem> problem_;
  std::shared_ptr<const FlightModel> model_;
  std::vector<std::shared_ptr<const ReplanningProblem>> sample_problems_;
  std::vector<std::unique_ptr<RouteEvaluator>> evaluators_;
  int allowed_ = 0;
  bool sampled_ = false;
  bool reject_early_ = false;
  std::unique_ptr<WorkerPool> pool_;

  mutable std::mutex mutex_;
  long calls_ = 0, calls_unique_ = 0, legs_uncached_ = 0;
  std::unordered_set<std::vector<int>, RouteHash> seen_;
  std::vector<long> failed_;  // per sample: evaluations it failed (the rejection order)
};

}  // namespace pdm
