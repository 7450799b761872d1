// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/waypoint_limits.h"

#include <cmath>
#include <numbers>

#include "io/number_text.h"
#include "io/scenario_reader.h"
#include "model/aerodynamics.h"
#include "model/atmosphere.h"
#include "model/battery_energy.h"
#include "model/battery_model.h"

namespace pdm {
namespace {

// C_L of a balanced turn at `bank_rad` (eq 11 with gamma = 0): n m g / (q S), n = 1 / cos(bank).
double liftCoefficient(const VehicleParams& v, double density_kgpm3, double airspeed_mps, double bank_rad) {
  const double lift_n = v.mass_kg * kGravity_mps2 / std::cos(bank_rad);
  return 2.0 * lift_n / (density_kgpm3 * airspeed_mps * airspeed_mps * v.wing_area_m2);
}

// The energy the full pack stores above its end of discharge (SoC 0), at the vehicle's initial SoC.
double packEnergyJ(const VehicleParams& v) {
  const BatteryModel pack(v.packParams());
  return storedEnergyJ(pack, pack.initialState(v.initial_soc));
}

}  // namespace

AirspeedWindow waypointAirspeedWindow(const VehicleParams& vehicle, double altitude_amsl_m) {
  return {levelStallSpeed_mps(vehicle, altitude_amsl_m), 2.0 * vehicle.cruise_speed_mps};
}

std::vector<WaypointWarning> waypointWarnings(const VehicleParams& vehicle, double home_alt_amsl_m,
                                              const Waypoint& w) {
  std::vector<WaypointWarning> out;
  if (!kWaypointZRange_m.contains(w.z_m) || !kWaypointBankRange_deg.contains(w.bank_deg)) return out;
  const double altitude_m = home_alt_amsl_m + w.z_m;
  const AirspeedWindow window = waypointAirspeedWindow(vehicle, altitude_m);

  // The simulator flies the turn toward a waypoint at its bank (sim/leg_planner.cpp): a wing that holds
  // level flight there may still stall in that turn, and every route through the waypoint then fails.
  if (window.aboveStall(w.airspeed_mps) && window.belowMax(w.airspeed_mps)) {
    const double rho = isaAtmosphere(altitude_m).density_kgpm3;
    const double bank_rad = w.bank_deg * std::numbers::pi / 180.0;
    const double cl = liftCoefficient(vehicle, rho, w.airspeed_mps, bank_rad);
    if (cl > vehicle.cl_max) {
      const double turn_stall = Aerodynamics(vehicle).stallSpeed(rho, bank_rad);
      out.push_back({WaypointWarning::Kind::TurnStall, "airspeed_mps",
                     "at " + fixedNumber(w.airspeed_mps, 1) + " m/s the " + fixedNumber(w.bank_deg, 0) +
                         " deg banked turn toward it needs C_L " + fixedNumber(cl, 2) + " > C_L,max " +
                         fixedNumber(vehicle.cl_max, 2) + " in the air at " + fixedNumber(altitude_m, 0) +
                         " m AMSL (density " + fixedNumber(rho, 3) + " kg/m^3): it stalls below " +
                         fixedNumber(turn_stall, 1) + " m/s, so every route through it fails"});
    }
  }

  // Potential energy is a floor on what reaching the height costs: m g z, drawn from the pack through the
  // best efficiencies the drive has (eq 17 with eta_p at its maximum). More than the pack stores:
  // unreachable.
  if (w.z_m > 0.0) {
    const double chain = vehicle.eta_p_max * vehicle.eta_m_nominal * vehicle.eta_t;
    const double climb_j = vehicle.mass_kg * kGravity_mps2 * w.z_m / chain;
    const double pack_j = packEnergyJ(vehicle);
    if (climb_j > pack_j)
      out.push_back({WaypointWarning::Kind::ClimbEnergy, "z_m",
                     "the climb to " + fixedNumber(w.z_m, 0) + " m above home alone needs at least " +
                         fixedNumber(climb_j / kJoulesPerWattHour, 0) +
                         " Wh (m g z through the drive's best efficiency " + fixedNumber(chain, 2) +
                         ") but the full pack stores " + fixedNumber(pack_j / kJoulesPerWattHour, 0) +
                         " Wh: the " + fixedNumber(vehicle.mass_kg, 1) + " kg aircraft cannot reach it"});
  }
  return out;
}

}  // namespace pdm
