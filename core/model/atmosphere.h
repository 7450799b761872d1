// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// International Standard Atmosphere (ISO 2533): density, temperature and kinematic viscosity at an altitude
// AMSL, through the troposphere (to 11 km), the isothermal lower stratosphere (to 20 km) and the layer above
// (+1 K/km to 32 km), so every altitude a scenario allows (home up to 10 km, waypoints up to 20 km above it)
// gets the air it has.

namespace pdm {

inline constexpr double kGravity_mps2 = 9.80665;

struct AtmosphereSample {
  double density_kgpm3;
  double temperature_k;
  double kinematic_viscosity_m2ps;
};

// Altitude in metres above mean sea level; clamped to [-1000, 32000] m, the range of the layers used.
[[nodiscard]] AtmosphereSample isaAtmosphere(double altitude_amsl_m);

}  // namespace pdm
