// SPDX-License-Identifier: GPL-3.0-or-later
// Quantiles and the one-sided Clopper-Pearson bounds against values known in closed form or from tables.
#include "uncertainty/sample_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pdm {

TEST(SampleStatistics, QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v{1, 2, 3, 4, 5};
  EXPECT_DOUBLE_EQ(quantileOfSorted(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantileOfSorted(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantileOfSorted(v, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(quantileOfSorted(v, 0.05), 1.2);  // h = 4 * 0.05 = 0.2
  const auto s = summarize({5, 1, 4, 2, 3});
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->mean, 3.0);
  EXPECT_DOUBLE_EQ(s->p95, 4.8);
  EXPECT_FALSE(summarize({}));
}

TEST(SampleStatistics, ClopperPearsonUpperBoundMatchesKnownValues) {
  // Zero failures in n trials: the bound solves (1 - p)^n = alpha, so 59 trials are the classic "about 5 %".
  EXPECT_NEAR(clopperPearsonUpper(0, 59), 1.0 - std::pow(0.05, 1.0 / 59.0), 1e-12);
  EXPECT_NEAR(clopperPearsonUpper(0, 59), 0.0495, 5e-4);
  // 5 failures in 100: the exact one-sided bound p solves P(X <= 5 | 100, p) = 0.05, p = 0.1023 (the design
  // note's "0.105" is a rounded reading). Checked against the binomial sum, independently of Boost.
  const double p = clopperPearsonUpper(5, 100);
  double cdf = 0.0, term = std::pow(1.0 - p, 100);  // P(X = 0)
  for (int k = 0; k <= 5; ++k) {
    cdf += term;
    term *= (100.0 - k) / (k + 1.0) * p / (1.0 - p);
  }
  EXPECT_NEAR(cdf, 0.05, 1e-9);
  EXPECT_NEAR(p, 0.1023, 1e-4);
  // Every trial failed: certainly possible that p = 1.
  EXPECT_DOUBLE_EQ(clopperPearsonUpper(10, 10), 1.0);
  // Monotone in the failures.
  EXPECT_LT(clopperPearsonUpper(1, 100), clopperPearsonUpper(2, 100));
}

TEST(SampleStatistics, ClopperPearsonLowerBoundMirrorsTheUpper) {
  // All n succeeded: the lower bound on the success probability is alpha^(1/n).
  EXPECT_NEAR(clopperPearsonLower(200, 200), std::pow(0.05, 1.0 / 200.0), 1e-12);
  EXPECT_NEAR(clopperPearsonLower(95, 100), 1.0 - clopperPearsonUpper(5, 100), 1e-12);
  EXPECT_DOUBLE_EQ(clopperPearsonLower(0, 10), 0.0);
}

}  // namespace pdm
