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

}  // namespace pdm
