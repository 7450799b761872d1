// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/atmosphere.h"

#include <gtest/gtest.h>

namespace pdm {

TEST(Atmosphere, SeaLevelMatchesIsa) {
  const auto a = isaAtmosphere(0.0);
  EXPECT_NEAR(a.density_kgpm3, 1.225, 1e-3);
  EXPECT_NEAR(a.temperature_k, 288.15, 1e-9);
  EXPECT_NEAR(a.kinematic_viscosity_m2ps, 1.46e-5, 0.02e-5);
}

TEST(Atmosphere, DensityAt1000mMatchesIsaTable) {
  EXPECT_NEAR(isaAtmosphere(1000.0).density_kgpm3, 1.1117, 1e-3);
}

// Above the tropopause the air keeps thinning: the lower stratosphere is isothermal at 216.65 K, the next
// layer warms by 1 K/km. The values are the ISA table's at geopotential altitudes (US Standard Atmosphere
// 1976, table I), which the formula uses; before the stratosphere was modelled, every altitude above 11 km
// got 11 km's air (0.364 kg/m^3), so a waypoint at 15 km looked twice as dense as it is.
TEST(Atmosphere, StratosphereMatchesIsaTable) {
  const auto a15 = isaAtmosphere(15000.0);
  EXPECT_NEAR(a15.temperature_k, 216.65, 1e-9);
  EXPECT_NEAR(a15.density_kgpm3, 0.19367, 2e-4);
  EXPECT_NEAR(isaAtmosphere(20000.0).density_kgpm3, 0.088035, 1e-4);
  const auto a25 = isaAtmosphere(25000.0);
  EXPECT_NEAR(a25.temperature_k, 221.65, 1e-9);
  EXPECT_NEAR(a25.density_kgpm3, 0.039466, 1e-4);
}

TEST(Atmosphere, IsContinuousAtTheLayerBoundariesAndKeepsThinning) {
  for (double h : {11000.0, 20000.0}) {
    EXPECT_NEAR(isaAtmosphere(h - 1e-6).density_kgpm3, isaAtmosphere(h + 1e-6).density_kgpm3, 1e-8) << h;
    EXPECT_NEAR(isaAtmosphere(h - 1e-6).temperature_k, isaAtmosphere(h + 1e-6).temperature_k, 1e-6) << h;
  }
  double previous = isaAtmosphere(-1000.0).density_kgpm3;
  for (double h = -500.0; h <= 32000.0; h += 500.0) {
    const double rho = isaAtmosphere(h).density_kgpm3;
    EXPECT_LT(rho, previous) << h;
    previous = rho;
  }
}

}  // namespace pdm
