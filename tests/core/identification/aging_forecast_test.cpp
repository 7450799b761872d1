// SPDX-License-Identifier: GPL-3.0-or-later
#include "identification/aging_forecast.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/capacity_history_reader.h"
#include "mission/seeded_random.h"

namespace pdm {
namespace {

// Capacity c0 exp(-lambda k) over cycles 1..n with N(0, noise) and, optionally, rests that add `jump_ah`
// decaying with a 5-cycle time constant at the given cycles.
CapacityHistory syntheticFade(double c0, double lambda, int n, double noise, std::uint64_t seed,
                              std::vector<int> rests = {}, double jump_ah = 0.0) {
  CapacityHistory h;
  h.file = "synthetic";
  SeededRandom rng(seed);
  for (int k = 1; k <= n; ++k) {
    double regen = 0.0;
    for (int r : rests)
      if (k >= r) regen += jump_ah * std::exp(-(k - r) / 5.0);
    h.cycle.push_back(k);
    h.capacity_ah.push_back(c0 * std::exp(-lambda * k) + regen + noise * rng.normal());
  }
  return h;
}

AgingOptions options(int train, double eol, int samples = 1000) {
  AgingOptions o;
  o.train = train;
  o.eol_ah = eol;
  o.samples = samples;
  return o;
}

// An exponential fade whose trend crosses 1.4 Ah at cycle 200.
const double kLambda = std::log(2.0 / 1.4) / 200.0;

TEST(AgingForecast, SyntheticExponentialFadeGivesBackItsEndOfLife) {
  const CapacityHistory h = syntheticFade(2.0, kLambda, 300, 0.004, 3);
  const AgingForecast f = forecastAging(h, options(120, 1.4));
  ASSERT_TRUE(f.eol_p5 && f.eol_p50 && f.eol_p95);
  // 80 cycles ahead of the data: the median within 10 cycles (5 %) of the truth, which the band holds.
  EXPECT_NEAR(*f.eol_p50, 200, 10);
  EXPECT_LE(*f.eol_p5, 200);
  EXPECT_GE(*f.eol_p95, 200);
  EXPECT_LT(*f.eol_p5, *f.eol_p50);
  EXPECT_GT(*f.eol_p95, *f.eol_p50);
  // The fade rate there is lambda c(120) ~ 3.3 mAh per cycle.
  EXPECT_NEAR(f.fade_rate_p50_ah, kLambda * 2.0 * std::exp(-kLambda * 120), 0.15 * kLambda * 2.0);
  EXPECT_TRUE(f.rest_cycles.empty());
  ASSERT_EQ(f.predicted.size(), static_cast<std::size_t>(900 - 120));
  EXPECT_EQ(f.predicted.front().cycle, 121);
  for (const CycleBand& b : f.predicted) EXPECT_TRUE(b.p5 <= b.p50 && b.p50 <= b.p95) << b.cycle;
}

TEST(AgingForecast, NoiseFreeFadeIsForecastTightly) {
  const CapacityHistory h = syntheticFade(2.0, kLambda, 300, 0.0, 1);
  const AgingForecast f = forecastAging(h, options(150, 1.4));
  ASSERT_TRUE(f.eol_p50);
  EXPECT_NEAR(*f.eol_p50, 200, 3);
}

TEST(AgingForecast, RestsAreSeenAndDoNotPullTheEndOfLifeEarly) {
  // The same fade with three rests of +50 mAh in training: the regeneration decays, the trend stays.
  const CapacityHistory h = syntheticFade(2.0, kLambda, 300, 0.003, 5, {30, 60, 95}, 0.05);
  const AgingForecast f = forecastAging(h, options(120, 1.4));
  EXPECT_EQ(f.rest_cycles, (std::vector<int>{30, 60, 95}));
  ASSERT_TRUE(f.eol_p50);
  EXPECT_NEAR(*f.eol_p50, 200, 12);
  EXPECT_GT(f.rest_rate_per_cycle, 0.0);
}

TEST(AgingForecast, ACellThatFadesTooSlowlyIsNotPredictedToReachTheThreshold) {
  // 0.2 mAh per cycle from 2 Ah: 1.4 Ah would take 3000 cycles, far past the horizon of 3 x 300.
  CapacityHistory h = syntheticFade(2.0, 0.0001, 300, 0.003, 2);
  const AgingForecast f = forecastAging(h, options(100, 1.4));
  EXPECT_FALSE(f.eol_p50.has_value());
  EXPECT_FALSE(f.eol_p95.has_value());
  EXPECT_EQ(f.horizon_cycle, 900);
}

TEST(AgingForecast, AnEndOfLifeInTrainingIsThatCycle) {
  const CapacityHistory h = syntheticFade(2.0, kLambda, 300, 0.0, 1);
  const AgingForecast f = forecastAging(h, options(250, 1.4));
  EXPECT_TRUE(f.eol_in_training);
  EXPECT_EQ(f.eol_p5, firstCycleBelow(h, 1.4));
  EXPECT_EQ(f.eol_p50, f.eol_p5);
  EXPECT_EQ(f.eol_p95, f.eol_p5);
}

TEST(AgingForecast, IsDeterministicForASeed) {
  const CapacityHistory h = syntheticFade(2.0, kLambda, 300, 0.004, 3);
  const AgingForecast a = forecastAging(h, options(120, 1.4));
  const AgingForecast b = forecastAging(h, options(120, 1.4));
  EXPECT_EQ(a.eol_p50, b.eol_p50);
  ASSERT_EQ(a.predicted.size(), b.predicted.size());
  for (std::size_t i = 0; i < a.predicted.size(); ++i) EXPECT_EQ(a.predicted[i].p50, b.predicted[i].p50);
  AgingOptions other = options(120, 1.4);
  other.seed = 2;
  const AgingForecast c = forecastAging(h, other);
  EXPECT_NE(a.predicted.back().p50, c.predicted.back().p50);
  ASSERT_TRUE(c.eol_p50);
  EXPECT_NEAR(*c.eol_p50, *a.eol_p50, 10);  // another seed: the same answer within the model's spread
}

TEST(AgingForecast, SixtyCyclesOfB0005BracketItsEndOfLife) {
  const CapacityHistoryRead r =
      readCapacityHistoryCsv(std::filesystem::path(PDM_TEST_DATA_DIR) / "battery" / "b0005_capacity.csv");
  ASSERT_TRUE(r.history) << r.error;
  const AgingForecast f = forecastAging(*r.history, options(60, 1.4, 2000));
  ASSERT_TRUE(f.eol_p5 && f.eol_p50);
  EXPECT_EQ(firstCycleBelow(*r.history, 1.4), 125);
  EXPECT_NEAR(*f.eol_p50, 125, 10);
  EXPECT_LE(*f.eol_p5, 125);
  EXPECT_TRUE(!f.eol_p95 || *f.eol_p95 >= 125);
  EXPECT_EQ(f.rest_cycles.size(), 3u);  // the rises at cycles 20, 31 and 48
}

TEST(AgingForecast, BadOptionsAreNamed) {
  const CapacityHistory h = syntheticFade(2.0, kLambda, 50, 0.0, 1);
  auto message = [&](AgingOptions o) {
    try {
      (void)forecastAging(h, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(options(2, 1.4)).find("--train"), std::string::npos);
  EXPECT_NE(message(options(51, 1.4)).find("--train"), std::string::npos);
  EXPECT_NE(message(options(20, 0.0)).find("--eol"), std::string::npos);
  AgingOptions o = options(20, 1.4);
  o.horizon_cycle = 10;
  EXPECT_NE(message(o).find("--horizon"), std::string::npos);
  o = options(20, 1.4, 0);
  EXPECT_NE(message(o).find("--samples"), std::string::npos);
}

TEST(AgingForecast, CapacityAtInterpolatesAndClamps) {
  CapacityHistory h{"h", {1, 3}, {2.0, 1.8}};
  EXPECT_DOUBLE_EQ(capacityAt(h, 2), 1.9);
  EXPECT_DOUBLE_EQ(capacityAt(h, 0), 2.0);
  EXPECT_DOUBLE_EQ(capacityAt(h, 9), 1.8);
  EXPECT_FALSE(firstCycleBelow(h, 1.0).has_value());
}

}  // namespace
}  // namespace pdm
