// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/atmosphere.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdm {
namespace {

constexpr double kT0 = 288.15;    // K, sea level
constexpr double kP0 = 101325.0;  // Pa
constexpr double kR = 287.05287;  // J/(kg K)
constexpr double kTropopause_m = 11000.0;
constexpr double kStratosphereTop_m = 20000.0;
constexpr double kLapseTroposphere = 0.0065;   // K/m, temperature falls
constexpr double kLapseStratosphere = -0.001;  // K/m from 20 km: temperature rises
constexpr double kTopOfTable_m = 32000.0;      // the layers below cover every altitude a scenario allows

// Pressure at the top of a layer with a linear temperature profile (lapse != 0) or an isothermal one.
double layerPressure(double p_base, double t_base, double lapse, double dh) {
  if (lapse == 0.0) return p_base * std::exp(-kGravity_mps2 * dh / (kR * t_base));
  const double t = t_base - lapse * dh;
  return p_base * std::pow(t / t_base, kGravity_mps2 / (lapse * kR));
}

AtmosphereSample computeIsaAtmosphere(double altitude_amsl_m) {
  const double h = std::clamp(altitude_amsl_m, -1000.0, kTopOfTable_m);
  double t = 0.0, p = 0.0;
  const double t11 = kT0 - kLapseTroposphere * kTropopause_m;  // 216.65 K, constant up to 20 km
  if (h <= kTropopause_m) {
    t = kT0 - kLapseTroposphere * h;
    p = layerPressure(kP0, kT0, kLapseTroposphere, h);
  } else {
    const double p11 = layerPressure(kP0, kT0, kLapseTroposphere, kTropopause_m);
    if (h <= kStratosphereTop_m) {
      t = t11;
      p = layerPressure(p11, t11, 0.0, h - kTropopause_m);
    } else {
      const double p20 = layerPressure(p11, t11, 0.0, kStratosphereTop_m - kTropopause_m);
      t = t11 - kLapseStratosphere * (h - kStratosphereTop_m);
      p = layerPressure(p20, t11, kLapseStratosphere, h - kStratosphereTop_m);
    }
  }
  const double rho = p / (kR * t);
  // Sutherland's law for the dynamic viscosity of air.
  const double mu = 1.458e-6 * std::pow(t, 1.5) / (t + 110.4);
  return {rho, t, mu / rho};
}

}  // namespace

AtmosphereSample isaAtmosphere(double altitude_amsl_m) {
  // The leg planner and the leg bounds ask for the same altitude many times in a row (a leg's start for
  // its stall, thrust and speed-change checks, each speed band of a bound): the last answer, per thread.
  thread_local double last_altitude_m = std::numeric_limits<double>::quiet_NaN();
  thread_local AtmosphereSample last{};
  if (altitude_amsl_m == last_altitude_m) return last;
  last_altitude_m = altitude_amsl_m;
  last = computeIsaAtmosphere(altitude_amsl_m);
  return last;
}

}  // namespace pdm
