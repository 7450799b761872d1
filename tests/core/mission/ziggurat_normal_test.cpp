// SPDX-License-Identifier: GPL-3.0-or-later
// The ziggurat's draws (mission/ziggurat_normal.h) are standard normal: seeded draws against the normal
// law. Every tolerance comes from the sample size n: the moments of 10^6 draws within 5 standard errors of
// their estimators (sd(mean) = 1/sqrt(n), sd(variance) = sqrt(2/n), sd(mean of x^4) = sqrt(96/n)), the
// Kolmogorov-Smirnov distance of 10^7 below its 0.1 % critical value 1.95/sqrt(n), and the share beyond the
// base layer's edge R (the tail, drawn by its own method) within 5 binomial standard errors.
#include "mission/ziggurat_normal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pdm {
namespace {

constexpr std::size_t kDraws = 1'000'000;
constexpr double kR = 3.442619855899;  // the edge of the base layer

std::vector<double> draws(std::uint64_t seed) {
  SeededRandom rng(seed);
  std::vector<double> x(kDraws);
  for (double& v : x) v = zigguratNormal(rng);
  return x;
}

double normalCdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

}  // namespace

TEST(ZigguratNormal, MomentsAreTheStandardNormals) {
  const std::vector<double> x = draws(2026);
  double m1 = 0.0, m2 = 0.0, m4 = 0.0;
  for (double v : x) {
    m1 += v;
    m2 += v * v;
    m4 += v * v * v * v;
  }
  const double n = static_cast<double>(kDraws);
  m1 /= n;
  m2 /= n;
  m4 /= n;
  EXPECT_LT(std::abs(m1), 5.0 / std::sqrt(n));
  EXPECT_LT(std::abs(m2 - 1.0), 5.0 * std::sqrt(2.0 / n));
  EXPECT_LT(std::abs(m4 - 3.0), 5.0 * std::sqrt(96.0 / n));
}

TEST(ZigguratNormal, DistributionPassesKolmogorovSmirnov) {
  // 10^7 draws (a wedge accepted without its density check moves the law by 9e-4, which 10^6 draws cannot
  // tell from chance: critical value 1.95e-3), counted on a grid of 1e-3 over [-8, 8]. The distance on the
  // grid is at most the true distance, so the 0.1 % critical value keeps its level.
  constexpr std::size_t kMany = 10'000'000;
  constexpr double kLo = -8.0, kStep = 1e-3;
  constexpr std::size_t kBins = 16'000;
  std::vector<std::size_t> below(kBins + 1, 0);  // below[j]: draws under kLo + j kStep
  SeededRandom rng(7);
  for (std::size_t i = 0; i < kMany; ++i) {
    const double v = zigguratNormal(rng);
    const double j = std::ceil((v - kLo) / kStep);  // the first grid point above v
    ++below[static_cast<std::size_t>(std::clamp(j, 0.0, static_cast<double>(kBins)))];
  }
  const double n = static_cast<double>(kMany);
  double d = 0.0, cumulative = 0.0;
  for (std::size_t j = 0; j <= kBins; ++j) {
    cumulative += static_cast<double>(below[j]);
    const double x = kLo + static_cast<double>(j) * kStep;
    if (j < kBins) d = std::max(d, std::abs(cumulative / n - normalCdf(x)));
  }
  std::cout << "[ figures  ] Kolmogorov-Smirnov distance of 10^7 draws on a 1e-3 grid: " << d
            << " (0.1 % critical value " << 1.95 / std::sqrt(n) << ")\n";
  EXPECT_LT(d, 1.95 / std::sqrt(n));
}

TEST(ZigguratNormal, TailBeyondTheBaseLayerHasItsShare) {
  const std::vector<double> x = draws(99);
  const double p = std::erfc(kR / std::sqrt(2.0));  // P(|X| > R)
  const double n = static_cast<double>(kDraws);
  const auto beyond =
      static_cast<double>(std::count_if(x.begin(), x.end(), [](double v) { return std::abs(v) > kR; }));
  EXPECT_LT(std::abs(beyond - n * p), 5.0 * std::sqrt(n * p * (1.0 - p)));
  // Both signs: the tail's sign comes from the first point's.
  const auto negative =
      static_cast<double>(std::count_if(x.begin(), x.end(), [](double v) { return v < -kR; }));
  EXPECT_LT(std::abs(negative - 0.5 * beyond), 5.0 * std::sqrt(0.25 * beyond));
}

TEST(ZigguratNormal, IsAPureFunctionOfTheGeneratorsState) {
  SeededRandom a(5), b(5);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(zigguratNormal(a), zigguratNormal(b));
  EXPECT_EQ(a.next(), b.next());
}

}  // namespace pdm
