// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/reward_step.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pdm {

double wholeRewardStep(const std::vector<double>& rewards) {
  long long g = 0;
  for (double r : rewards) {
    if (r != std::round(r) || std::abs(r) > 1e9) return 0.0;
    g = std::gcd(g, static_cast<long long>(std::llround(std::abs(r))));
  }
  return static_cast<double>(g);
}

double roundDownToStep(double bound, double step) {
  if (step <= 0.0 || !std::isfinite(bound)) return bound;
  const double eps = 1e-6 * std::max(1.0, std::abs(bound));
  return step * std::floor((bound + eps) / step);
}

}  // namespace pdm
