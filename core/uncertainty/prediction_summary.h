// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The statistics of a route's prediction under uncertainty (docs/uncertainty.md section 4, docs/formats.md#prediction-under-uncertainty-the-command-line
// `predict --json`): P(failure) with its one-sided 95 % Clopper-Pearson bound, failures by reason, and a
// {mean, p5, p50, p95} summary of each outcome over all samples (failed ones at their failure values); the
// time of failure over the failed ones. The unscented transform leaves the failure keys empty. Plain data.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "uncertainty/sample_outcome.h"
#include "uncertainty/sample_statistics.h"

namespace pdm {

enum class PredictionMethod { MonteCarlo, Unscented };

// "mc" or "ut", as `pdm predict --method` and its JSON name them.
[[nodiscard]] std::string_view predictionMethodName(PredictionMethod m);

struct PredictionSummary {
  PredictionMethod method = PredictionMethod::MonteCarlo;
  int samples = 0;
  std::uint64_t seed = 0;
  double risk = 0.05;
  std::optional<int> failures;
  std::optional<int> allowed;
  std::optional<double> p_failure;
  std::optional<double> p_failure_upper;
  std::map<std::string, int> failure_reasons;
  Summary reward, reward_collected, soc_end, max_motor_temp_c, duration_s, energy_index_end, health_index_end,
      margin;
  std::optional<Summary> failure_time_s;
  double wall_s = 0.0;
  int threads = 1;

  // Within the chance constraint: failures <= allowed (Monte Carlo), the mean point gets home (unscented).
  bool within_risk = true;
};

// The Monte-Carlo summary of the outcomes of `seed`'s samples at level `risk`.
[[nodiscard]] PredictionSummary summarizeOutcomes(const std::vector<SampleOutcome>& outcomes, std::uint64_t seed,
                                                  double risk);

}  // namespace pdm
