// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A route's prediction under the scenario's uncertainty, for the candidate list (P(failure) and its bound),
// the curves (5-95 % bands, the median, the alive fraction) and the map (where the failed samples ended):
// Monte Carlo on the evaluation stream (out of sample for a risk-aware plan, which uses the planning stream),
// from the replanning point, on the core's worker pool. Depends on (scenario, route, samples) only, not on
// the thread count. Qt-free; any thread.
#include <memory>
#include <optional>
#include <vector>

#include "mission/point_of_no_return.h"
#include "mission/replanning_problem.h"
#include "parallel/work_control.h"
#include "uncertainty/banded_curves.h"
#include "uncertainty/prediction_summary.h"

namespace pdm::station {

struct UncertainPrediction {
  PredictionSummary summary;
  BandedCurves curves;  // from the replanning point
  struct Point {
    double x_m, y_m;
  };
  std::vector<Point> failures;  // where each failed sample ended
  // The point of no return at the risk level (uncertainty/risk_point_of_no_return.h), when asked for.
  std::optional<PointOfNoReturn> no_return_at_risk;
  int no_return_samples = 0;
  double risk = 0.05;
};

// Samples of the point of no return at the risk level, which the station computes for the initial route
// and the best candidate only (each sample is a search of up to a few hundred direct returns).
inline constexpr int kNoReturnSamples = 50;

struct UncertainOptions {
  int samples = 200;
  double curve_dt_s = 0.0;                          // 0: the scenario's dt
  double risk = 0.0;                                // 0: the scenario's uncertainty.risk
  // > 0: also the point of no return at the risk level over this many samples (a search per sample, so a
  // few dozen; 0: none).
  int no_return_samples = 0;
  // Its stop ends the run (the result is then null); report(done, samples) after each sample, serialised.
  WorkControl control;
};

// Null when the scenario has no uncertainty block or the run was cancelled.
[[nodiscard]] std::shared_ptr<const UncertainPrediction> predictUncertain(
    const std::shared_ptr<const ReplanningProblem>& nominal, const std::vector<int>& route,
    const UncertainOptions& options);

}  // namespace pdm::station
