// SPDX-License-Identifier: GPL-3.0-or-later
// A case with a known answer (issue 10, item 8): with only the initial SoC uncertain, a constant-current
// discharge's end of discharge is increasing in that SoC, so its q-quantile is the deterministic end of
// discharge at the SoC's q-quantile, mean + sigma z_q. Checked within the Monte-Carlo error of a sample
// quantile.
#include "uncertainty/sampled_discharge.h"

#include <gtest/gtest.h>

#include <cmath>

#include "uncertainty/sample_statistics.h"

namespace pdm {

TEST(SampledDischarge, EndOfDischargeQuantilesAreTheDischargesAtTheSocQuantiles) {
  const BatteryParams cell = BatteryParams::defaultCell();
  DischargeOptions o;
  o.current_a = 4.0;
  o.dt_s = 30.0;
  o.initial_soc = 0.8;
  const double sigma = 0.05;
  const int n = 400;
  const SampledDischarge d = sampledDischarge(cell, o, sigma, n, 3);
  ASSERT_EQ(d.not_reached, 0);
  ASSERT_EQ(d.eod_s.size(), static_cast<std::size_t>(n));
  std::vector<double> eod = d.eod_s;
  std::sort(eod.begin(), eod.end());
  auto eodAt = [&](double soc) {
    DischargeOptions x = o;
    x.initial_soc = soc;
    return simulateConstantCurrentDischarge(cell, x).eod_time_s;
  };
  // The slope dEOD/dSoC, to turn the SoC quantile's sampling error into seconds.
  const double slope = (eodAt(0.81) - eodAt(0.79)) / 0.02;
  ASSERT_GT(slope, 1000.0);
  struct Q {
    double q, z;
  };
  for (const Q& c : {Q{0.05, -1.6448536}, Q{0.25, -0.6744898}, Q{0.5, 0.0}, Q{0.75, 0.6744898}, Q{0.95, 1.6448536}}) {
    const double expected = eodAt(o.initial_soc + sigma * c.z);
    // The sample q-quantile's standard error is sqrt(q (1 - q) / n) / density at the quantile, here
    // sigma sqrt(q (1 - q) / n) / phi(z) in SoC; 4 of those, in seconds.
    const double phi = std::exp(-0.5 * c.z * c.z) / std::sqrt(2.0 * M_PI);
    const double se = slope * sigma * std::sqrt(c.q * (1.0 - c.q) / n) / phi;
    EXPECT_NEAR(quantileOfSorted(eod, c.q), expected, 4.0 * se) << "q = " << c.q;
  }
}

TEST(SampledDischarge, WithoutSpreadEverySampleIsTheDeterministicDischarge) {
  DischargeOptions o;
  o.current_a = 4.0;
  o.dt_s = 60.0;
  o.initial_soc = 0.6;
  const SampledDischarge d = sampledDischarge(BatteryParams::defaultCell(), o, 0.0, 3, 1);
  const double t = simulateConstantCurrentDischarge(BatteryParams::defaultCell(), o).eod_time_s;
  for (double e : d.eod_s) EXPECT_EQ(e, t);
}

}  // namespace pdm
