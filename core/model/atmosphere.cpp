// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/atmosphere.h"

#include <algorithm>
#include <cmath>

namespace pdm {

AtmosphereSample isaAtmosphere(double altitude_amsl_m) {
  constexpr double kT0 = 288.15;      // K
  constexpr double kP0 = 101325.0;    // Pa
  constexpr double kLapse = 0.0065;   // K/m
  constexpr double kR = 287.05287;    // J/(kg K)
  const double h = std::clamp(altitude_amsl_m, -1000.0, 11000.0);
  const double t = kT0 - kLapse * h;
  const double p = kP0 * std::pow(t / kT0, kGravity_mps2 / (kLapse * kR));
  const double rho = p / (kR * t);
  // Sutherland's law for the dynamic viscosity of air.
  const double mu = 1.458e-6 * std::pow(t, 1.5) / (t + 110.4);
  return {rho, t, mu / rho};
}

}  // namespace pdm
