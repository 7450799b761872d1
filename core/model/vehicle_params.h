// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Every physical parameter of the vehicle (SIMULATOR.md sections 2-7), SI units with the unit in the name.
// A plain value type loaded from a `pdm-vehicle` file; the file holds each value with its unit and source.
#include <map>
#include <string>

#include "model/battery_params.h"
#include "model/profile_drag_table.h"

namespace pdm {

struct VehicleParams {
  std::string name = "edge540";

  // Airframe and aerodynamics.
  double mass_kg = 15.0;
  double wing_area_m2 = 1.07;
  double wing_span_m = 2.54;
  double span_efficiency = 0.8;          // e in C_D,i = C_L^2 / (pi e AR)
  double airframe_cd0 = 0.016;            // parasite drag of fuselage, tail, gear added to C_D,p
  double cl_max = 1.2;                   // stall: v_stall = sqrt(2 m g / (rho S C_L,max))
  double gamma_max_deg = 15.0;           // steepest commanded climb or descent
  double accel_mps2 = 0.5;               // commanded acceleration of speed-change segments
  double default_airspeed_mps = 35.0;    // for waypoints that give none
  double default_bank_deg = 20.0;        // for waypoints that give none

  // Propulsion.
  double cruise_speed_mps = 35.0;        // v_c of eq 18: eta_p is highest here
  double eta_p_max = 0.8;                // eq 18
  double eta_t = 0.95;                   // transmission (wiring, controller) efficiency, eq 17
  double eta_m_nominal = 0.85;           // healthy motor efficiency [P]
  double motor_max_power_w = 6000.0;     // electrical power limit of one motor
  double propeller_diameter_m = 0.66;    // [P], informational

  // Motor thermal model (eqs 21-22).
  double motor_resistance_ohm = 0.03;
  double motor_thermal_inertia_j_per_k = 3500.0;   // C_t
  // Forced convection: the housing's h scales as (airspeed / cruise_speed)^n (0: the paper's constant h).
  double motor_cooling_speed_exponent = 0.0;
  double motor_nominal_temp_c = 45.0;              // T_o, reached in straight level cruise at v_c
  double standard_ambient_c = 20.0;                // T_s, calibration ambient of the cooling system
  double ambient_temp_c = 20.0;                    // T_a, ambient during the mission
  double motor_temp_limit_c = 70.0;                // housing limit [P]
  double battery_temp_limit_c = 60.0;              // Li-Po limit
  double initial_motor_temp_c = 45.0;              // housing temperature when the mission starts (airborne)

  // Battery: the published cell, its LiPo adjustment, and the pack.
  BatteryParams cell = BatteryParams::defaultCell();
  int cells_series = 10;
  double pack_charge_c = 43200.0;        // [P] total stored charge = qMax of the pack
  double resistance_scale = 0.1;         // applied to Rs, Rcp0, Rcp1 of the cell (LiPo-like)
  double capacitance_scale = 10.0;       // applied to Cs, Ccp (keeps the RC time constants)
  double initial_soc = 1.0;

  ProfileDragTable profile_drag;

  // Provenance kept from the vehicle file so that a save writes it back: parameter name -> source text.
  std::string description;
  std::map<std::string, std::string> parameter_sources;

  [[nodiscard]] double aspectRatio() const { return wing_span_m * wing_span_m / wing_area_m2; }
  [[nodiscard]] double parallelFactor() const { return pack_charge_c / cell.qMax; }
  // The cell after the LiPo adjustment, before pack scaling.
  [[nodiscard]] BatteryParams adjustedCell() const {
    BatteryParams c = cell;
    c.Rs *= resistance_scale;
    c.Rcp0 *= resistance_scale;
    c.Rcp1 *= resistance_scale;
    c.Cs *= capacitance_scale;
    c.Ccp *= capacitance_scale;
    return c;
  }
  [[nodiscard]] BatteryParams packParams() const { return adjustedCell().pack(cells_series, parallelFactor()); }

  bool operator==(const VehicleParams&) const = default;
};

}  // namespace pdm
