// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Monte-Carlo prediction of a route (docs/uncertainty.md section 4; NASA ProgPy's MonteCarlo is the anchor): N
// samples of one stream flown on the core's worker pool, each from the replanning point (or take-off), sample
// i the same whatever the thread count, so the result depends on (scenario, route, seed, N) only. Unlike
// ProgPy, a failed sample stays in every statistic at its failure values (dropping it would bias the means
// toward survivors), and an alive-fraction curve shows how many have not failed. Cancel and progress from any
// thread. A pure function apart from those callbacks.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "mission/replanning_problem.h"
#include "mission/uncertainty_settings.h"
#include "parallel/work_control.h"
#include "uncertainty/banded_curves.h"
#include "uncertainty/prediction_summary.h"
#include "uncertainty/sample_streams.h"

namespace pdm {

struct MonteCarloOptions {
  int samples = 200;
  std::uint64_t seed = 1;
  SampleStream stream = SampleStream::Planning;
  int threads = 1;
  double risk = 0.05;
  bool curves = false;       // record trajectories and build the banded curves
  double curve_dt_s = 0.0;   // their output interval; 0: the scenario's dt
  std::vector<double> band_quantiles;  // further quantiles of the curves (the loop's deviation band)
  // When set, sample i is sample(i) instead of the draw (seed, stream, i) of `settings`: the mission loop
  // predicts from its belief. Called from the worker threads: must be thread-safe and a pure function of i.
  std::function<std::shared_ptr<const ReplanningProblem>(std::size_t i)> sample;
  // Its stop ends the run early (the result is then partial, `cancelled`); report(done, samples) after each
  // sample, serialised.
  WorkControl control;
  [[nodiscard]] bool valid() const { return samples >= 1 && threads >= 1 && risk > 0.0 && risk < 1.0; }
};

struct MonteCarloResult {
  PredictionSummary summary;
  std::vector<SampleOutcome> outcomes;  // sample i at index i
  std::optional<BandedCurves> curves;
  bool cancelled = false;
};

// Flies `route` (ids after the problem's start, ending at home) on N samples of `settings`.
[[nodiscard]] MonteCarloResult predictMonteCarlo(const std::shared_ptr<const ReplanningProblem>& nominal,
                                                 const UncertaintySettings& settings, const std::vector<int>& route,
                                                 const MonteCarloOptions& options);

}  // namespace pdm
