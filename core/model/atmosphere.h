// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// International Standard Atmosphere, troposphere (below 11 km): density and temperature at an altitude AMSL.

namespace pdm {

inline constexpr double kGravity_mps2 = 9.80665;

struct AtmosphereSample {
  double density_kgpm3;
  double temperature_k;
  double kinematic_viscosity_m2ps;
};

// Altitude in metres above mean sea level; clamped to [-1000, 11000] m, the range of the formula used.
[[nodiscard]] AtmosphereSample isaAtmosphere(double altitude_amsl_m);

}  // namespace pdm
