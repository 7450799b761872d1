// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/battery_discharge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pdm {
namespace {

DischargeResult discharge(double current_a, double dt_s,
                          const BatteryParams& p = BatteryParams::defaultCell()) {
  DischargeOptions o;
  o.current_a = current_a;
  o.dt_s = dt_s;
  return simulateConstantCurrentDischarge(p, o);
}

// The NASA ProgPy BatteryCircuit reference (docs/simulator.md#battery-and-temperatures): one default cell at a constant 4 A.
TEST(BatteryDischarge, MatchesReferenceDischargeAt4A) {
  const DischargeResult r = discharge(4.0, 1.0);
  ASSERT_TRUE(r.reached_eod);
  EXPECT_NEAR(r.eod_time_s, 1830.8, 1.0);
  ASSERT_GT(r.samples.size(), 1200u);
  EXPECT_EQ(r.samples[600].t_s, 600.0);
  EXPECT_NEAR(r.samples[600].voltage_v, 3.4317, 2e-3);
  EXPECT_EQ(r.samples[1200].t_s, 1200.0);
  EXPECT_NEAR(r.samples[1200].voltage_v, 3.2761, 2e-3);
}

TEST(BatteryDischarge, SamplesEveryDtFromZeroAndLastExactlyAtEod) {
  const DischargeResult r = discharge(4.0, 10.0);
  ASSERT_TRUE(r.reached_eod);
  const std::size_t n = r.samples.size();
  ASSERT_EQ(n, static_cast<std::size_t>(std::floor(r.eod_time_s / 10.0)) + 2);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    EXPECT_EQ(r.samples[i].t_s, 10.0 * static_cast<double>(i));
    EXPECT_GT(r.samples[i].voltage_v, 3.0);
  }
  // The root, not the next multiple of dt.
  EXPECT_EQ(r.samples.back().t_s, r.eod_time_s);
  EXPECT_NE(std::fmod(r.eod_time_s, 10.0), 0.0);
  EXPECT_NEAR(r.samples.back().voltage_v, 3.0, 1e-6);
  EXPECT_EQ(r.samples.front().soc, 1.0);
  EXPECT_NEAR(r.samples.front().voltage_v, 4.183, 1e-6);
}

TEST(BatteryDischarge, VoltageAndSocFallMonotonically) {
  const DischargeResult r = discharge(4.0, 5.0);
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    EXPECT_LT(r.samples[i].voltage_v, r.samples[i - 1].voltage_v) << r.samples[i].t_s;
    EXPECT_LT(r.samples[i].soc, r.samples[i - 1].soc) << r.samples[i].t_s;
  }
}

TEST(BatteryDischarge, EodTimeDoesNotDependOnTheSamplePeriod) {
  const double fine = discharge(4.0, 0.5).eod_time_s;
  EXPECT_NEAR(discharge(4.0, 5.0).eod_time_s, fine, 1e-3);
  EXPECT_NEAR(discharge(4.0, 60.0).eod_time_s, fine, 1e-3);
}

TEST(BatteryDischarge, DoubleCurrentEndsSooner) {
  const DischargeResult r4 = discharge(4.0, 5.0);
  const DischargeResult r8 = discharge(8.0, 5.0);
  ASSERT_TRUE(r8.reached_eod);
  // At twice the current the charge drawn to EOD is at most that of 4 A (larger drops end it earlier).
  EXPECT_LT(r8.eod_time_s, 0.5 * r4.eod_time_s);
  EXPECT_GT(r8.samples.back().soc, r4.samples.back().soc);
}

TEST(BatteryDischarge, StopsAtMaxTimeWithoutEod) {
  DischargeOptions o;
  o.current_a = 0.01;  // ~8 days to empty the cell
  o.dt_s = 100.0;
  o.max_time_s = 1000.0;
  const DischargeResult r = simulateConstantCurrentDischarge(BatteryParams::defaultCell(), o);
  EXPECT_FALSE(r.reached_eod);
  ASSERT_EQ(r.samples.size(), 11u);
  EXPECT_EQ(r.samples.back().t_s, 1000.0);
  EXPECT_GT(r.samples.back().voltage_v, 4.0);
}

TEST(BatteryDischarge, StartBelowVeodEndsAtZero) {
  BatteryParams p;
  p.VEOD = 4.5;  // above the 4.183 V of a full cell
  const DischargeResult r = discharge(4.0, 1.0, p);
  EXPECT_TRUE(r.reached_eod);
  EXPECT_EQ(r.eod_time_s, 0.0);
  EXPECT_EQ(r.samples.size(), 1u);
}

TEST(BatteryDischarge, OptionsValidateNamesTheBadField) {
  DischargeOptions o;
  std::string error;
  EXPECT_FALSE(o.validate(&error));  // current_a defaults to 0
  EXPECT_NE(error.find("current_a"), std::string::npos);
  o.current_a = 4.0;
  EXPECT_TRUE(o.validate());
  o.dt_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(o.validate(&error));
  EXPECT_NE(error.find("dt_s"), std::string::npos);
  EXPECT_THROW((void)simulateConstantCurrentDischarge(BatteryParams::defaultCell(), o),
               std::invalid_argument);
}

}  // namespace
}  // namespace pdm
