// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/deviation_trigger.h"

#include <gtest/gtest.h>

namespace pdm {
namespace {

// A band of SoC [0.4, 0.6] and motor temperatures [20, 40] C from t = 0 to 1000 s.
BandedCurves flatBand() {
  BandedCurves c;
  c.t_s = {0.0, 1000.0};
  c.quantiles = {0.01, 0.99};
  for (Band& b : c.bands) b.quantiles = {{0.0, 0.0}, {0.0, 0.0}};
  c.bands[static_cast<std::size_t>(BandQuantity::Soc)].quantiles = {{0.4, 0.4}, {0.6, 0.6}};
  c.bands[static_cast<std::size_t>(BandQuantity::Motor1Temp)].quantiles = {{20.0, 20.0}, {40.0, 40.0}};
  c.bands[static_cast<std::size_t>(BandQuantity::Motor2Temp)].quantiles = {{20.0, 20.0}, {40.0, 40.0}};
  return c;
}

DmSettings settings() {
  DmSettings d;
  d.deviation_samples = 5;
  d.min_replan_interval_s = 30.0;
  return d;
}

TEST(DeviationTrigger, FiresAfterConsecutiveSamplesOutside) {
  DeviationTrigger t(settings());
  t.setBand(flatBand());
  int fired_at = -1;
  for (int k = 100; k < 120 && fired_at < 0; ++k)
    if (auto f = t.update({static_cast<double>(k), 0.3, 30.0, 30.0}, 0.0)) {
      fired_at = k;
      EXPECT_EQ(f->quantity, "soc");
      EXPECT_DOUBLE_EQ(f->band_lo, 0.4);
    }
  EXPECT_EQ(fired_at, 104);  // the fifth consecutive sample outside
}

TEST(DeviationTrigger, InsideOrInterruptedNeverFires) {
  DeviationTrigger t(settings());
  t.setBand(flatBand());
  for (int k = 0; k < 200; ++k) {
    // Four outside, one inside, repeated: never five in a row.
    const double soc = k % 5 == 4 ? 0.5 : 0.35;
    EXPECT_FALSE(t.update({static_cast<double>(k) + 100.0, soc, 30.0, 42.0 - (k % 5 == 4 ? 5.0 : 0.0)}, 0.0));
  }
}

TEST(DeviationTrigger, WaitsForTheMinimumIntervalAndRearmsOnlyAfterReturning) {
  DeviationTrigger t(settings());
  t.setBand(flatBand());
  // Outside from t = 10 s, but the last replanning was at 0: not before 30 s.
  std::optional<DeviationFiring> first;
  for (int k = 10; k < 60 && !first; ++k) first = t.update({static_cast<double>(k), 0.7, 30.0, 30.0}, 0.0);
  ASSERT_TRUE(first);
  EXPECT_DOUBLE_EQ(first->t_s, 30.0);
  // Still outside: disarmed (hysteresis) however long it stays there.
  for (int k = 31; k < 200; ++k) EXPECT_FALSE(t.update({static_cast<double>(k), 0.7, 30.0, 30.0}, 30.0));
  // Back inside for five samples re-arms it; then five outside fire again.
  for (int k = 200; k < 205; ++k) EXPECT_FALSE(t.update({static_cast<double>(k), 0.5, 30.0, 30.0}, 30.0));
  EXPECT_TRUE(t.armed());
  std::optional<DeviationFiring> second;
  for (int k = 205; k < 215 && !second; ++k)
    second = t.update({static_cast<double>(k), 0.5, 45.0, 30.0}, 30.0);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->quantity, "motor1_temp_c");
  EXPECT_DOUBLE_EQ(second->t_s, 209.0);
}

// The band is of the vehicle's paths; an estimate is judged with a margin of 3 of its own standard
// deviations, at least 0.03 of SoC and 1 C.
TEST(DeviationTrigger, AnEstimateWithinItsMarginDoesNotFire) {
  DeviationTrigger t(settings());
  t.setBand(flatBand());
  for (int k = 100; k < 200; ++k) EXPECT_FALSE(t.update({static_cast<double>(k), 0.395, 40.9, 19.1}, 0.0));
  // An uncertain estimate (sd 0.02: margin 0.06) 0.05 below the band is not a deviation either...
  for (int k = 200; k < 300; ++k)
    EXPECT_FALSE(t.update({static_cast<double>(k), 0.35, 30.0, 30.0, 0.02, 0.1, 0.1}, 0.0));
  // ...but a confident one is.
  std::optional<DeviationFiring> f;
  for (int k = 300; k < 310 && !f; ++k)
    f = t.update({static_cast<double>(k), 0.35, 30.0, 30.0, 0.001, 0.1, 0.1}, 0.0);
  ASSERT_TRUE(f);
  EXPECT_DOUBLE_EQ(f->margin, 0.03);
}

TEST(DeviationTrigger, NoBandNoFiring) {
  DeviationTrigger t(settings());
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(t.update({static_cast<double>(k), 0.0, 100.0, 100.0}, -1000.0));
}

}  // namespace
}  // namespace pdm
