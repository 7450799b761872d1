// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/sample_statistics.h"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <cmath>
#include <numeric>

namespace pdm {

double quantileOfSorted(const std::vector<double>& v, double q) {
  const double h = (static_cast<double>(v.size()) - 1.0) * std::clamp(q, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::optional<Summary> summarize(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  Summary s;
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  s.p5 = quantileOfSorted(values, 0.05);
  s.p25 = quantileOfSorted(values, 0.25);
  s.p50 = quantileOfSorted(values, 0.50);
  s.p75 = quantileOfSorted(values, 0.75);
  s.p95 = quantileOfSorted(values, 0.95);
  return s;
}

double clopperPearsonUpper(int failures, int trials, double alpha) {
  if (trials <= 0) return 1.0;
  return boost::math::binomial_distribution<>::find_upper_bound_on_p(trials, failures, alpha);
}

double clopperPearsonLower(int successes, int trials, double alpha) {
  if (trials <= 0 || successes <= 0) return 0.0;
  return boost::math::binomial_distribution<>::find_lower_bound_on_p(trials, successes, alpha);
}

}  // namespace pdm
