// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/vehicle_param_table.h"

#include <array>

namespace pdm {
namespace {

using R = ValueRange;
using V = VehicleParams;
using B = BatteryParams;

constexpr double kAbsoluteZero_c = -273.15;
constexpr R kTemperature_c = R::open(kAbsoluteZero_c, 1000.0);

constexpr VehicleParamSpec real(std::string_view name, std::string_view unit, double V::*m, R range) {
  return {name, unit, m, nullptr, range};
}

constexpr std::array kVehicleParams = {
    real("mass_kg", "kg", &V::mass_kg, R::positive()),
    real("wing_area_m2", "m^2", &V::wing_area_m2, R::positive()),
    real("wing_span_m", "m", &V::wing_span_m, R::positive()),
    real("span_efficiency", "-", &V::span_efficiency, R::fraction()),
    real("airframe_cd0", "-", &V::airframe_cd0, R::nonNegative()),
    real("cl_max", "-", &V::cl_max, R::positive()),
    real("gamma_max_deg", "deg", &V::gamma_max_deg, R::open(0.0, 90.0)),
    real("accel_mps2", "m/s^2", &V::accel_mps2, R::positive()),
    real("default_airspeed_mps", "m/s", &V::default_airspeed_mps, R::positive()),
    real("default_bank_deg", "deg", &V::default_bank_deg, R::openClosed(0.0, 60.0)),
    real("cruise_speed_mps", "m/s", &V::cruise_speed_mps, R::positive()),
    real("eta_p_max", "-", &V::eta_p_max, R::fraction()),
    real("eta_t", "-", &V::eta_t, R::fraction()),
    real("eta_m_nominal", "-", &V::eta_m_nominal, R::fraction()),
    real("motor_max_power_w", "W", &V::motor_max_power_w, R::positive()),
    real("propeller_diameter_m", "m", &V::propeller_diameter_m, R::positive()),
    real("motor_resistance_ohm", "ohm", &V::motor_resistance_ohm, R::nonNegative()),
    real("motor_thermal_inertia_j_per_k", "J/K", &V::motor_thermal_inertia_j_per_k, R::positive()),
    real("motor_cooling_speed_exponent", "-", &V::motor_cooling_speed_exponent, R::closed(0.0, 2.0)),
    real("motor_nominal_temp_c", "degC", &V::motor_nominal_temp_c, kTemperature_c),
    real("standard_ambient_c", "degC", &V::standard_ambient_c, kTemperature_c),
    real("ambient_temp_c", "degC", &V::ambient_temp_c, kTemperature_c),
    real("motor_temp_limit_c", "degC", &V::motor_temp_limit_c, kTemperature_c),
    real("battery_temp_limit_c", "degC", &V::battery_temp_limit_c, kTemperature_c),
    real("initial_motor_temp_c", "degC", &V::initial_motor_temp_c, kTemperature_c),
    VehicleParamSpec{"cells_series", "-", nullptr, &V::cells_series, R::closed(1.0, 1000.0)},
    VehicleParamSpec{"cells_parallel", "-", &V::cells_parallel, nullptr, R::positive(), true},
    real("pack_charge_c", "C", &V::pack_charge_c, R::positive()),
    real("resistance_scale", "-", &V::resistance_scale, R::positive()),
    real("capacitance_scale", "-", &V::capacitance_scale, R::positive()),
    real("initial_soc", "-", &V::initial_soc, R::fraction()),
};

constexpr std::array kCellParams = {
    CellParamSpec{"qMax", "C", &B::qMax, R::positive()},
    CellParamSpec{"CMax", "C", &B::CMax, R::positive()},
    CellParamSpec{"VEOD", "V", &B::VEOD, R::positive()},
    CellParamSpec{"VDropoff", "V", &B::VDropoff, R::positive()},
    CellParamSpec{"Rp", "ohm", &B::Rp, R::positive()},
    CellParamSpec{"Cbp0", "F", &B::Cbp0, R::any()},
    CellParamSpec{"Cbp1", "F", &B::Cbp1, R::any()},
    CellParamSpec{"Cbp2", "F", &B::Cbp2, R::any()},
    CellParamSpec{"Cbp3", "F", &B::Cbp3, R::any()},
    CellParamSpec{"Rs", "ohm", &B::Rs, R::positive()},
    CellParamSpec{"Cs", "F", &B::Cs, R::positive()},
    CellParamSpec{"Rcp0", "ohm", &B::Rcp0, R::positive()},
    CellParamSpec{"Rcp1", "ohm", &B::Rcp1, R::nonNegative()},
    CellParamSpec{"Rcp2", "-", &B::Rcp2, R::any()},
    CellParamSpec{"Ccp", "F", &B::Ccp, R::positive()},
    CellParamSpec{"Ta", "K", &B::Ta, R::positive()},
    CellParamSpec{"Jt", "J/K", &B::Jt, R::positive()},
    CellParamSpec{"ha", "W/K", &B::ha, R::positive()},
    CellParamSpec{"hcp", "-", &B::hcp, R::nonNegative()},
    CellParamSpec{"hcs", "-", &B::hcs, R::nonNegative()},
};

}  // namespace

std::span<const VehicleParamSpec> vehicleParamSpecs() {
  return kVehicleParams;
}
std::span<const CellParamSpec> cellParamSpecs() {
  return kCellParams;
}

}  // namespace pdm
