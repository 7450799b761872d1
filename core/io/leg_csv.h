// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Writes a flight's leg table as CSV (docs/formats.md#command-line, `simulate --legs`): one row per leg in order,
// numbers in their shortest round-trip form with '.' whatever the locale. An empty `from` is the flight's
// start away from a waypoint (the fault point); empty arrival values mark a leg that failed.
#include <ostream>
#include <string_view>
#include <vector>

#include "mission/leg_table.h"

namespace pdm {

inline constexpr std::string_view kLegCsvHeader =
    "from,to,duration_s,energy_wh,soc_arrival,motor_temp_arrival_c,margin";

void writeLegCsv(const std::vector<LegRow>& rows, std::ostream& out);

}  // namespace pdm
