// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What every planner shares while it searches: a fresh RouteEvaluator (so the counters are the run's own),
// the stop condition, the progress sink, the best feasible route so far (planning/route_score.h: the paper's
// first-found rule for `bt` and `pf`, else ties go to the larger margin), the ranked candidates and the
// anytime history. evaluate() may be called from several threads;
// offer() lets a parallel planner feed results in a fixed order so its outcome does not depend on threads.
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mission/route_evaluator.h"
#include "planning/plan_result.h"
#include "planning/progress_sink.h"
#include "planning/route_score.h"
#include "planning/sampled_bounds.h"
#include "planning/stop_condition.h"
#include "uncertainty/sampled_evaluator.h"

namespace pdm {

class SearchContext {
 public:
  SearchContext(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                ProgressSink* progress, std::string planner, TieRule tie_rule = TieRule::Margin,
                std::size_t max_candidates = 20);

  [[nodiscard]] const ReplanningProblem& problem() const { return *problem_; }
  [[nodiscard]] SampledEvaluator& evaluator() { return evaluator_; }
  // The rung of the model ladder the evaluator flies (mission/flight_model.h): its fast model and bounds.
  [[nodiscard]] const FlightModel& model() const { return evaluator_.model(); }
  // The admissible bounds of a node (per sample under a chance constraint), built on first use.
  [[nodiscard]] const SampledBounds& bounds();

  // Where a route may end (ReplanningProblem::terminals): home first, then the rally points. A planner
  // ends a route at each of them where it would end it at home (evaluateCompletions).
  [[nodiscard]] const std::vector<int>& terminals() const { return problem_->terminals; }
  // A simulator call (path ending at a terminal): counted, and offered as a solution when feasible. Under a
  // chance constraint an infeasible path may be rejected early (its failures then a lower bound, its other
  // figures those of one failed sample): everything else of it is exact only when it is feasible.
  Evaluation evaluate(const std::vector<int>& path);
  // prefix + t for every terminal t, each a counted call offered when feasible; the best of them (a
  // feasible one first, then by reward, failures and margin; the one ending at home when none is
  // feasible), with its route in *route. With home the only terminal: exactly evaluate(prefix + home).
  Evaluation evaluateCompletions(const std::vector<int>& prefix, std::vector<int>* route = nullptr);
  // Whether `a` is the better completion of a prefix than `b`, as evaluateCompletions ranks them.
  [[nodiscard]] static bool betterCompletion(const Evaluation& a, const Evaluation& b);
  // Evaluates without offering (for planners that offer in their own order), every figure exact.
  Evaluation evaluateOnly(const std::vector<int>& path) { return evaluator_.evaluate(path); }
  // Forward legs only (no return): counted in legs, never a solution; rejected early like evaluate().
  Evaluation evaluatePrefix(const std::vector<int>& prefix) {
    return evaluator_.evaluatePrefix(prefix, SampledEvaluator::Need::Verdict);
  }
  // One sample of the chance constraint alone (the PF's stochastic mode); never a solution by itself.
  Evaluation evaluateSample(std::size_t sample, const std::vector<int>& path) {
    return evaluator_.evaluateSample(sample, path);
  }
  void offer(const std::vector<int>& path, const Evaluation& e);

  // True once the stop condition holds or the progress sink asked to stop; stays true.
  bool shouldStop();
  // Whether a stop request or the deadline holds (not the call and leg budgets, which only the search's
  // own steps move): for work inside one step, such as a bound evaluation. Thread-safe.
  [[nodiscard]] bool deadlineOrRequest() const { return stop_.shouldStop(EvaluationCounters{}); }
  // Reports to the sink, at most every 100 ms unless `force`.
  void reportProgress(long iteration, double fraction = -1.0, bool force = false);

  [[nodiscard]] bool hasSolution() const;
  [[nodiscard]] double bestReward() const;
  // Whether a route with reward <= reward_ub, failures >= failures_lb and margin <= margin_ub could still
  // replace the best route (always, before the first solution): the cut test of search nodes.
  [[nodiscard]] bool mayImprove(double reward_ub, double margin_ub, int failures_lb = 0) const;
  [[nodiscard]] TieRule tieRule() const { return tie_rule_; }
  [[nodiscard]] std::vector<int> bestRoute() const;

  // The result: Stopped if the search was cut short, else Optimal when `proven_optimal`, Feasible with a
  // solution, Infeasible without.
  PlanResult finish(bool proven_optimal, long iterations);

 private:
  [[nodiscard]] double elapsed() const;
  [[nodiscard]] Candidate candidateFor(const std::vector<int>& path, const Evaluation& e) const;

  std::shared_ptr<const ReplanningProblem> problem_;
  SampledEvaluator evaluator_;
  std::unique_ptr<SampledBounds> bounds_;
  StopCondition stop_;
  ProgressSink* progress_;
  std::string planner_;
  TieRule tie_rule_;
  std::size_t max_candidates_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_report_;
  bool stopped_ = false;

  mutable std::mutex mutex_;
  bool has_solution_ = false;
  Candidate best_;
  std::vector<Candidate> candidates_;
  std::vector<AnytimePoint> history_;
};

}  // namespace pdm
