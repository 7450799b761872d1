// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Lift and drag of the airframe (paper eqs 1-6, 11): lift required for a flight condition, angle of attack
// from thin-airfoil theory, profile drag from the C_D,p(alpha, Re) table plus the airframe parasite drag,
// induced drag from lifting-line theory. Immutable after construction; safe to share between threads.
#include "model/vehicle_params.h"

namespace pdm {

struct FlightCondition {
  double airspeed_mps = 30.0;
  double gamma_rad = 0.0;        // flight-path angle, positive climbing
  double bank_rad = 0.0;
  double altitude_amsl_m = 0.0;
};

struct AeroForces {
  double lift_n = 0.0;
  double drag_n = 0.0;
  double cl = 0.0;
  double cd = 0.0;
  double alpha_rad = 0.0;
  double reynolds = 0.0;
  double density_kgpm3 = 0.0;
};

class Aerodynamics {
 public:
  explicit Aerodynamics(const VehicleParams& vehicle);

  // Balanced flight: L = m g cos(gamma) / cos(phi) (eq 11); C_L = 2 L / (rho v^2 S); alpha = C_L / (2 pi) (eq 6);
  // C_D = C_D,p(alpha, Re) + dC_D0 + C_L^2 / (pi e AR) (eq 5).
  [[nodiscard]] AeroForces forces(const FlightCondition& fc) const;
  // Same with the density already known (the hot path evaluates it once per segment).
  [[nodiscard]] AeroForces forces(const FlightCondition& fc, double density_kgpm3, double kinematic_viscosity) const;

  // v_stall = sqrt(2 m g / (rho S C_L,max)) / sqrt(cos phi).
  [[nodiscard]] double stallSpeed(double density_kgpm3, double bank_rad = 0.0) const;
  // Horizontal turn radius of a balanced turn: r = v^2 cos(gamma) / (g tan(phi)).
  [[nodiscard]] static double turnRadius(double airspeed_mps, double bank_rad, double gamma_rad);

 private:
  const VehicleParams* vehicle_;   // borrowed: the vehicle outlives the model
  double aspect_ratio_;
  double mean_chord_m_;
};

}  // namespace pdm
