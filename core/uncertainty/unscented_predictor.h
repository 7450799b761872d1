// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The unscented transform of a route's prediction (docs/uncertainty.md section 4; ProgPy's
// UnscentedTransformPredictor is the anchor): 2n + 1 sigma points over the n scalar Gaussian sources (gusts
// and process noise are paths, not scalars, and are left out), each flown like a Monte-Carlo sample. Scaled
// UT with alpha = 1, beta = 2, kappa = 0: points at +-sqrt(n) sigma, weights 1/(2n), the centre weighted 0 in
// the mean and 2 in the spread. It gives means and spreads (p5 / p95 as mean -/+ 1.645 sd, p50 the mean) at
// a fraction of the cost, and no failure probability. A pure function apart from `control` (cancel and
// progress from any thread).
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "mission/replanning_problem.h"
#include "mission/uncertainty_settings.h"
#include "parallel/work_control.h"
#include "uncertainty/banded_curves.h"
#include "uncertainty/prediction_summary.h"

namespace pdm {

struct UnscentedOptions {
  int threads = 1;
  double risk = 0.05;
  bool curves = false;
  double curve_dt_s = 0.0;
  // Its stop ends the run early (`cancelled`, the summary then meaningless); report(done, points) after each
  // sigma point, serialised.
  WorkControl control;
};

struct UnscentedResult {
  PredictionSummary summary;  // failure keys empty; within_risk: the centre point gets home
  std::optional<BandedCurves> curves;  // p50 = mean, p5 / p95 = mean -/+ 1.645 sd
  int sigma_points = 0;
  bool left_out_paths = false;  // the settings have gusts or process noise, which the transform omits
  bool cancelled = false;
};

[[nodiscard]] UnscentedResult predictUnscented(const std::shared_ptr<const ReplanningProblem>& nominal,
                                               const UncertaintySettings& settings, const std::vector<int>& route,
                                               const UnscentedOptions& options);

}  // namespace pdm
