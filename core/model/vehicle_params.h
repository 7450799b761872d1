// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Every physical parameter of the vehicle (docs/simulator.md), SI units with the unit in the name.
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

  // Battery: the published cell (or a fitted one), its LiPo adjustment, and the pack (docs/battery.md).
  BatteryParams cell = BatteryParams::defaultCell();
  // The cell file the vehicle file's `battery_cell` names (a path relative to the vehicle file, as written);
  // empty when the cell is given inline (the bundled ProgPy cell). A named (fitted) cell is a real cell:
  // resistance_scale and capacitance_scale do not apply to it.
  std::string battery_cell_file;
  std::string battery_cell_path;         // where that file was found when read (absolute); not written
  double cell_initial_soc = 1.0;         // the cell file's initial_soc: the model SoC of a charged cell
  int cells_series = 10;
  double cells_parallel = 0.0;           // > 0: given; 0: pack_charge_c / cell.qMax
  double pack_charge_c = 43200.0;        // [P] total stored charge = qMax of the pack
  double resistance_scale = 0.1;         // applied to Rs, Rcp0, Rcp1 of the bundled cell (LiPo-like)
  double capacitance_scale = 10.0;       // applied to Cs, Ccp of the bundled cell (keeps the RC time constants)
  double initial_soc = 1.0;              // at take-off, as a fraction of the charged cell
  // The pack's health (scenario `battery_health`, docs/battery.md): after the pack's scaling, qMax,
  // CMax and Cbp0..Cbp3 x capacity_fraction, Rs, Rcp0 and Rcp1 x resistance_factor. 1 and 1: as built.
  double capacity_fraction = 1.0;
  double resistance_factor = 1.0;

  ProfileDragTable profile_drag;

  // Provenance kept from the vehicle file so that a save writes it back: parameter name -> source text.
  std::string description;
  std::map<std::string, std::string> parameter_sources;

  [[nodiscard]] double aspectRatio() const { return wing_span_m * wing_span_m / wing_area_m2; }
  [[nodiscard]] double parallelFactor() const { return cells_parallel > 0.0 ? cells_parallel : pack_charge_c / cell.qMax; }
  [[nodiscard]] bool fittedCell() const { return !battery_cell_file.empty(); }
  // The cell after the LiPo adjustment (the bundled cell only), before pack scaling.
  [[nodiscard]] BatteryParams adjustedCell() const {
    BatteryParams c = cell;
    if (fittedCell()) return c;
    c.Rs *= resistance_scale;
    c.Rcp0 *= resistance_scale;
    c.Rcp1 *= resistance_scale;
    c.Cs *= capacitance_scale;
    c.Ccp *= capacitance_scale;
    return c;
  }
  // The pack as flown: the adjusted cell scaled to cells_series x parallelFactor(), then its health.
  [[nodiscard]] BatteryParams packParams() const {
    return adjustedCell().pack(cells_series, parallelFactor()).withHealth(capacity_fraction, resistance_factor);
  }
  // The model SoC at take-off: initial_soc below the charged cell's own SoC (1 for the bundled cell).
  [[nodiscard]] double startSoc() const {
    return cell_initial_soc == 1.0 ? initial_soc : initial_soc - (1.0 - cell_initial_soc);
  }

  bool operator==(const VehicleParams&) const = default;
};

}  // namespace pdm
