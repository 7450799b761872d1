// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Turns a replanning problem into its risk-aware form (docs/uncertainty.md section 5): K planning samples of
// the scenario's uncertainty (the planning stream of `seed`) and the allowed failures floor(risk K + 1e-9);
// the planners then evaluate every path on those samples. A pure function.
#include <cstdint>
#include <memory>

#include "mission/replanning_problem.h"
#include "mission/uncertainty_settings.h"

namespace pdm {

struct ChanceOptions {
  int samples = 200;
  double risk = 0.05;
  std::uint64_t seed = 1;
  int threads = 1;
  // The evaluation as before issue 21 (ChanceConstraint::reference) with the reference numerics of the
  // simulator (the turn scan, a restart per noise cell, the integrator's step capped at dt_s): the baseline
  // of `pdm bench latency`.
  bool reference = false;
  [[nodiscard]] bool valid() const { return samples >= 1 && risk > 0.0 && risk < 1.0 && threads >= 1; }
};

// The largest internal step of the integrator on the planning samples off the reference path: nothing records
// their flights, so the output interval dt_s need not cap the step; rtol and the absolute tolerances keep the
// accuracy (docs/simulator.md#numerics: the difference is measured in tests/core/uncertainty).
inline constexpr double kPlanningMaxStep_s = 20.0;
// The problem with the planning samples' numerics: the integrator's step up to kPlanningMaxStep_s, and the
// RODAS3 integrator instead of CVODE (sim/rosenbrock_integrator.h; its difference measured in the same
// tests).
[[nodiscard]] std::shared_ptr<const ReplanningProblem> withPlanningNumerics(const ReplanningProblem& problem);

// The problem with the simulator's reference numerics (SimulatorOptions: the turn scan, a restart per noise
// cell), everything else as it is.
[[nodiscard]] std::shared_ptr<const ReplanningProblem> withReferenceNumerics(
    const ReplanningProblem& problem);

// Throws std::invalid_argument for invalid options.
[[nodiscard]] std::shared_ptr<const ReplanningProblem> chanceConstrainedProblem(
    const std::shared_ptr<const ReplanningProblem>& nominal, const UncertaintySettings& settings,
    const ChanceOptions& options);

}  // namespace pdm
