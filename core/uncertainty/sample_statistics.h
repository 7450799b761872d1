// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Statistics of Monte-Carlo samples (docs/uncertainty.md section 4): quantiles by linear interpolation between
// order statistics (Hyndman & Fan type 7, as numpy's default), a {mean, p5, p50, p95} summary, and the exact
// one-sided Clopper-Pearson bounds of a binomial proportion (Boost.Math, never a hand-written inverse beta).
// Pure functions.
#include <optional>
#include <vector>

namespace pdm {

struct Summary {
  double mean = 0.0, p5 = 0.0, p25 = 0.0, p50 = 0.0, p75 = 0.0, p95 = 0.0;
};

// q in [0, 1] of `sorted` (ascending, not empty).
[[nodiscard]] double quantileOfSorted(const std::vector<double>& sorted, double q);
// Summary of the values (sorted by the call); nullopt when empty.
[[nodiscard]] std::optional<Summary> summarize(std::vector<double> values);

// Upper bound on the failure probability after `failures` in `trials` at one-sided level 1 - alpha (1 when
// every trial failed); and the lower bound on a success probability (0 when none succeeded).
[[nodiscard]] double clopperPearsonUpper(int failures, int trials, double alpha = 0.05);
[[nodiscard]] double clopperPearsonLower(int successes, int trials, double alpha = 0.05);

}  // namespace pdm
