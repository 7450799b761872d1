// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reads one measured discharge from a CSV file (docs/battery.md; docs/battery.md): columns found by
// name ignoring case (time `time_s` | `t_s` | `time` | `discharge_time`, current `current_a` | `current` |
// `current_measured`, voltage `voltage_v` | `voltage` | `voltage_measured`, optional temperature
// `temperature_c` | `temperature` | `temperature_measured`) or named by the caller; a negative median
// discharge current is flipped with a note; the discharge runs from the first row above half the median
// load current to the row before the first later one below it. Stateless functions, thread-safe.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "identification/measured_discharge.h"
#include "io/csv_table.h"

namespace pdm {

// Column names given by the user (`--time-column` ...); empty = found by the names above.
struct DischargeColumns {
  std::string time, current, voltage, temperature;
};

struct DischargeReadResult {
  std::optional<MeasuredDischarge> discharge;  // set exactly when error is empty
  std::string error;                           // names the file, and the row and column when there is one
  std::vector<std::string> notes;              // for stderr: a flipped sign, rows left out
};

// Fewer rows than this in the discharge is "too few rows" (a fit needs a curve, not a point).
inline constexpr std::size_t kMinDischargeRows = 5;

[[nodiscard]] DischargeReadResult readDischarge(const CsvTable& table, const DischargeColumns& columns = {});
[[nodiscard]] DischargeReadResult parseDischargeCsv(std::string_view text, const std::string& file,
                                                    const DischargeColumns& columns = {});
[[nodiscard]] DischargeReadResult readDischargeCsv(const std::filesystem::path& path,
                                                   const DischargeColumns& columns = {});

}  // namespace pdm
