// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan_job.h"

#include <algorithm>
#include <exception>

#include "planning/planner_registry.h"

namespace pdm::station {

PlanOutcome executePlanJob(const PlanJob& job, ProgressSink* progress) {
  PlanOutcome out;
  try {
    const PlannerRegistry registry = makePlannerRegistry();
    if (!registry.find(job.planner)) {
      out.error = "unknown planner '" + job.planner + "'";
      return out;
    }
    PlannerParams params = registry.paramsFor(job.planner);
    for (const auto& [name, value] : job.params)
      if (auto error = params.set(name, value)) {
        out.error = *error;
        return out;
      }
    const bool reuse =
        job.baseline && job.baseline->problem && job.baseline->problem->scenario == job.scenario;
    out.problem = reuse ? job.baseline->problem : buildReplanningProblem(job.scenario);
    auto planner = registry.create(job.planner, params);
    out.result = planner->solve(out.problem, job.stop, progress);
    out.result.planner = job.planner;
    // Row 1 of the candidate list is the planner's answer. The core ranks ties in reward by the energy left,
    // while best_route keeps the first route found, so on a tie the two can differ: put best first.
    auto& ranked = out.result.candidates;
    if (out.result.has_solution) {
      auto it = std::find_if(ranked.begin(), ranked.end(),
                             [&](const Candidate& c) { return c.route == out.result.best_route; });
      if (it == ranked.end())
        ranked.insert(ranked.begin(), out.result.best);
      else
        std::rotate(ranked.begin(), it, it + 1);
    }
    if (reuse && job.baseline->dt_s == job.curve_dt_s)
      out.initial = job.baseline->initial;
    else
      out.initial = predictInitialRoute(*out.problem, job.curve_dt_s);
    const std::size_t n = std::min(job.predicted_candidates, out.result.candidates.size());
    for (std::size_t i = 0; i < n; ++i)
      out.candidates.push_back(predictCandidate(*out.problem, out.result.candidates[i], job.curve_dt_s));
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace pdm::station
