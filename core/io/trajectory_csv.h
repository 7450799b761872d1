// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Writes a recorded trajectory as CSV with the columns of docs/formats.md#command-line (`simulate --csv`), always
// with '.' as the decimal point whatever the process locale.
#include <ostream>
#include <string_view>

#include "sim/trajectory.h"

namespace pdm {

inline constexpr std::string_view kTrajectoryCsvHeader =
    "t_s,x_m,y_m,z_m,airspeed_mps,heading_deg,gamma_deg,bank_deg,lift_n,drag_n,thrust_n,current_a,voltage_v,"
    "soc,battery_temp_c,motor1_temp_c,motor2_temp_c,energy_index,health_index,segment";

void writeTrajectoryCsv(const Trajectory& trajectory, std::ostream& out);

}  // namespace pdm
