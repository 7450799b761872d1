// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Motor housing temperature (paper eqs 21-22): C_t dT/dt = R I^2 + h(v) (T_a - T), with the heat transfer
// coefficient h chosen so that straight level cruise at the cruise current I_c settles at T_o. The housing
// is cooled by the airflow, so h may scale with airspeed as (v / v_c)^n (forced convection over a body:
// Nusselt ~ Re^0.5..0.8); n = 0 is the paper's constant h. Temperatures in kelvin. A plain value type; safe
// to share between threads. The closed forms below are at the reference speed (h itself).
#include <algorithm>
#include <cmath>

namespace pdm {

struct MotorThermal {
  double resistance_ohm = 0.03;
  double thermal_inertia_j_per_k = 3500.0;  // C_t
  double transfer_w_per_k = 0.35;           // h
  double ambient_k = 293.15;                // T_a
  double reference_speed_mps = 30.0;        // v_c: where h(v) = h
  double speed_exponent = 0.0;              // n

  // h at airspeed v (the airflow cools the housing; never below a still-air floor of 10 % of h).
  [[nodiscard]] double transferAt(double airspeed_mps) const {
    if (speed_exponent == 0.0) return transfer_w_per_k;
    return transfer_w_per_k *
           std::max(0.1, std::pow(std::max(airspeed_mps, 0.0) / reference_speed_mps, speed_exponent));
  }

  // eq 22: h = R I_c^2 / (T_o - T_s).
  [[nodiscard]] static double transferCoefficient(double resistance_ohm, double cruise_current_a,
                                                  double nominal_k, double standard_ambient_k) {
    return resistance_ohm * cruise_current_a * cruise_current_a / (nominal_k - standard_ambient_k);
  }
  [[nodiscard]] double derivative(double temp_k, double current_a) const {
    return derivative(temp_k, current_a, reference_speed_mps);  // h(v_c) = h
  }
  [[nodiscard]] double derivative(double temp_k, double current_a, double airspeed_mps) const {
    return derivativeWith(transferAt(airspeed_mps), temp_k, current_a);
  }
  // With h(v) already evaluated, so that both motors of one right-hand side share one transferAt().
  [[nodiscard]] double derivativeWith(double transfer_w_per_k_now, double temp_k, double current_a) const {
    return (resistance_ohm * current_a * current_a + transfer_w_per_k_now * (ambient_k - temp_k)) /
           thermal_inertia_j_per_k;
  }
  [[nodiscard]] double steadyState(double current_a) const {
    return ambient_k + resistance_ohm * current_a * current_a / transfer_w_per_k;
  }
  // Closed form at constant current: T(t) = T_ss + (T_0 - T_ss) exp(-h t / C_t).
  [[nodiscard]] double temperatureAfter(double temp0_k, double current_a, double t_s) const {
    const double ss = steadyState(current_a);
    return ss + (temp0_k - ss) * std::exp(-transfer_w_per_k * t_s / thermal_inertia_j_per_k);
  }
  // Time to reach `target_k` from `temp0_k` at constant current; infinity when never reached.
  [[nodiscard]] double timeToReach(double temp0_k, double current_a, double target_k) const {
    const double ss = steadyState(current_a);
    if (!(ss > target_k) || temp0_k >= target_k) return temp0_k >= target_k ? 0.0 : INFINITY;
    return thermal_inertia_j_per_k / transfer_w_per_k * std::log((ss - temp0_k) / (ss - target_k));
  }
};

}  // namespace pdm
