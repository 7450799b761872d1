// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan_job.h"

#include <algorithm>
#include <exception>
#include <string_view>

#include "parallel/worker_pool.h"
#include "planning/plan_service.h"

namespace pdm::station {
namespace {

// The initial route (unless the baseline has it) and the first kUncertainCandidates candidates under the
// scenario's uncertainty, reporting the share done; a cancel drops every uncertain prediction (partial bands
// would mislead).
void predictUnderUncertainty(const PlanJob& job, const std::shared_ptr<const ReplanningProblem>& nominal,
                             bool baseline_has_initial, ProgressSink* progress, PlanOutcome& out) {
  std::vector<RoutePrediction*> routes;
  if (!baseline_has_initial) routes.push_back(&out.initial);
  for (std::size_t i = 0; i < std::min(kUncertainCandidates, out.candidates.size()); ++i)
    routes.push_back(&out.candidates[i]);
  const WorkControl cancel;  // set when the job is cancelled during the predictions
  ProgressReport report;
  report.calls = out.result.counters.calls;
  report.legs = out.result.counters.legs;
  report.has_solution = out.result.has_solution;
  report.best_reward = out.result.best_reward;
  report.best_route = out.result.best_route;
  const double total = static_cast<double>(routes.size()) * job.prediction_samples;
  for (std::size_t k = 0; k < routes.size() && !cancel.stopRequested(); ++k) {
    UncertainOptions o;
    o.samples = job.prediction_samples;
    o.curve_dt_s = job.curve_dt_s;
    o.risk = job.risk;
    // The initial route and the planner's answer (row 1) also get their point of no return at the risk.
    const bool first_candidate = !out.candidates.empty() && routes[k] == &out.candidates.front();
    if (routes[k] == &out.initial || first_candidate)
      o.no_return_samples = std::min(kNoReturnSamples, job.prediction_samples);
    o.control = cancel.withProgress([&](long done, long, std::string_view) {
      if (job.stop.stopRequested()) cancel.requestStop();
      report.fraction = (static_cast<double>(k) * job.prediction_samples + static_cast<double>(done)) / total;
      if (progress) progress->report(report);
    });
    const std::vector<int>& route =
        routes[k] == &out.initial ? remainingInitialRoute(*nominal) : routes[k]->summary.route;
    routes[k]->uncertain = predictUncertain(nominal, route, o);
  }
  if (cancel.stopRequested())
    for (RoutePrediction* r : routes) r->uncertain.reset();
}

// The job as a request of the core's planning service (planning/plan_service.h): the parameters by name,
// the scenario's planning samples when risk-aware. The planner and its parameters are checked here, before
// the fault is flown to.
PlanServiceRequest serviceRequest(const PlanJob& job, ProgressSink* progress) {
  const PlannerRegistry registry = makePlannerRegistry();
  PlanServiceRequest req;
  req.planner = resolvePlanner(registry, job.planner);
  req.params = plannerParams(registry, req.planner, std::nullopt, job.params);  // the catch reports it
  req.stop = job.stop;
  req.progress = progress;
  if (job.risk > 0.0 && job.scenario.uncertainty) {
    req.uncertainty = *job.scenario.uncertainty;
    ChanceOptions chance;
    chance.risk = job.risk;
    chance.samples = job.risk_samples;
    chance.seed = job.scenario.simulation.seed;
    chance.threads = WorkerPool::hardwareThreads();
    req.chance = chance;
  }
  return req;
}

}  // namespace

PlanOutcome executePlanJob(const PlanJob& job, ProgressSink* progress) {
  PlanOutcome out;
  try {
    PlanServiceRequest request = serviceRequest(job, progress);
    const bool reuse =
        job.baseline && job.baseline->problem && job.baseline->problem->scenario == job.scenario;
    const std::shared_ptr<const ReplanningProblem> nominal =
        reuse ? job.baseline->problem : buildReplanningProblem(job.scenario);
    request.problem = nominal;
    PlanServiceResult run = runPlan(request);
    out.problem = run.problem;
    // Ranked by the service's one tie rule: row 1 of the candidate list is the planner's answer.
    out.result = std::move(run.result);
    const std::size_t n = std::min(job.predicted_candidates, out.result.candidates.size());
    if (!nominal->model) {
      // A kinematic scenario (docs/planning.md section 12) is planned but has nothing to fly: each ranked
      // row keeps the planner's own evaluation (reward, length), with no trajectory, legs or curves.
      for (std::size_t i = 0; i < n; ++i) {
        RoutePrediction planned;
        planned.summary = out.result.candidates[i];
        out.candidates.push_back(std::move(planned));
      }
      return out;
    }
    const bool same_baseline = reuse && job.baseline->dt_s == job.curve_dt_s;
    if (same_baseline)
      out.initial = job.baseline->initial;
    else
      out.initial = predictInitialRoute(*nominal, job.curve_dt_s);
    for (std::size_t i = 0; i < n; ++i)
      out.candidates.push_back(predictCandidate(*nominal, out.result.candidates[i], job.curve_dt_s));
    if (job.scenario.uncertainty && job.prediction_samples > 0 && !job.stop.stopRequested())
      predictUnderUncertainty(job, nominal,
                              same_baseline && job.baseline->uncertain_samples == job.prediction_samples,
                              progress, out);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace pdm::station
