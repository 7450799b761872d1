// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/chance_constrained_problem.h"

#include <algorithm>
#include <stdexcept>

#include "pdm/error.h"
#include "uncertainty/sample_set.h"

namespace pdm {

std::shared_ptr<const ReplanningProblem> withReferenceNumerics(const ReplanningProblem& problem) {
  auto p = std::make_shared<ReplanningProblem>(problem);
  p->sim_options.turn_solver = TurnSolver::Reference;
  p->sim_options.noise = NoiseIntegration::RestartPerCell;
  return p;
}

std::shared_ptr<const ReplanningProblem> withPlanningNumerics(const ReplanningProblem& problem) {
  auto p = std::make_shared<ReplanningProblem>(problem);
  p->sim_options.max_step_s = std::max(kPlanningMaxStep_s, p->sim_options.dt_s);
  p->sim_options.integrator = IntegratorKind::Rosenbrock;
  return p;
}

std::shared_ptr<const ReplanningProblem> chanceConstrainedProblem(
    const std::shared_ptr<const ReplanningProblem>& nominal, const UncertaintySettings& settings,
    const ChanceOptions& options) {
  if (!options.valid())
    throw ConfigurationError("risk-aware planning: samples >= 1, risk in (0, 1)", "ChanceOptions");
  // The reference path keeps today's numerics everywhere; the new one gives its samples the longer step.
  const std::shared_ptr<const ReplanningProblem> base =
      options.reference ? withReferenceNumerics(*nominal) : nominal;
  const SampleSet set(options.reference ? base : withPlanningNumerics(*nominal), settings, options.seed,
                      SampleStream::Planning, options.samples);
  auto chance = std::make_shared<ChanceConstraint>();
  for (std::size_t i = 0; i < set.size(); ++i) chance->samples.push_back(set.problem(i));
  chance->risk = options.risk;
  chance->allowed = UncertaintySettings::allowedFailures(options.risk, options.samples);
  chance->seed = options.seed;
  chance->threads = options.threads;
  chance->reference = options.reference;
  auto p = std::make_shared<ReplanningProblem>(*base);
  p->chance = std::move(chance);
  return p;
}

}  // namespace pdm
