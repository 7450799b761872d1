// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/aerodynamics.h"

#include <cmath>
#include <numbers>

#include "model/atmosphere.h"

namespace pdm {

Aerodynamics::Aerodynamics(const VehicleParams& vehicle)
    : vehicle_(&vehicle),
      aspect_ratio_(vehicle.aspectRatio()),
      mean_chord_m_(vehicle.wing_area_m2 / vehicle.wing_span_m) {}

AeroForces Aerodynamics::forces(const FlightCondition& fc) const {
  const auto atm = isaAtmosphere(fc.altitude_amsl_m);
  return forces(fc, atm.density_kgpm3, atm.kinematic_viscosity_m2ps);
}

AeroForces Aerodynamics::forces(const FlightCondition& fc, double density_kgpm3, double kinematic_viscosity) const {
  const VehicleParams& v = *vehicle_;
  AeroForces f;
  f.density_kgpm3 = density_kgpm3;
  f.lift_n = v.mass_kg * kGravity_mps2 * std::cos(fc.gamma_rad) / std::cos(fc.bank_rad);
  const double q_s = 0.5 * density_kgpm3 * fc.airspeed_mps * fc.airspeed_mps * v.wing_area_m2;
  f.cl = f.lift_n / q_s;
  f.alpha_rad = f.cl / (2.0 * std::numbers::pi);
  f.reynolds = fc.airspeed_mps * mean_chord_m_ / kinematic_viscosity;
  const double cd_profile = v.profile_drag.empty() ? 0.0 : v.profile_drag.cd(f.alpha_rad, f.reynolds);
  const double cd_induced = f.cl * f.cl / (std::numbers::pi * v.span_efficiency * aspect_ratio_);
  f.cd = cd_profile + v.airframe_cd0 + cd_induced;
  f.drag_n = q_s * f.cd;
  return f;
}

double Aerodynamics::stallSpeed(double density_kgpm3, double bank_rad) const {
  const VehicleParams& v = *vehicle_;
  const double level = std::sqrt(2.0 * v.mass_kg * kGravity_mps2 / (density_kgpm3 * v.wing_area_m2 * v.cl_max));
  return level / std::sqrt(std::cos(bank_rad));
}

double Aerodynamics::turnRadius(double airspeed_mps, double bank_rad, double gamma_rad) {
  return airspeed_mps * airspeed_mps * std::cos(gamma_rad) / (kGravity_mps2 * std::tan(bank_rad));
}

}  // namespace pdm
