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
    out.problem = buildReplanningProblem(job.scenario);
    auto planner = registry.create(job.planner, params);
    out.result = planner->solve(out.problem, job.stop, progress);
    out.result.planner = job.planner;
    if (out.result.candidates.empty() && out.result.has_solution) out.result.candidates.push_back(out.result.best);
    out.initial = predictInitialRoute(*out.problem, job.curve_dt_s);
    const std::size_t n = std::min(job.predicted_candidates, out.result.candidates.size());
    for (std::size_t i = 0; i < n; ++i)
      out.candidates.push_back(predictRoute(*out.problem, out.result.candidates[i].route, job.curve_dt_s));
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace pdm::station
