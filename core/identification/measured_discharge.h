// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One measured discharge of a cell as the battery fit uses it (docs/battery.md): the rows from the
// load's start to its end, time from the first loaded row, current positive while discharging. Plain value
// type; io/discharge_csv_reader fills it from a CSV file. SI units (s, A, V) and degrees Celsius for
// temperature.
#include <limits>
#include <string>
#include <vector>

namespace pdm {

struct MeasuredDischarge {
  std::string file;                   // where it came from, for messages and reports
  std::vector<double> t_s;            // s, 0 at the first loaded row, strictly increasing
  std::vector<double> current_a;      // A, > 0 discharging
  std::vector<double> voltage_v;      // V, at the cell terminals
  std::vector<double> temperature_c;  // C, cell surface; empty when the file has no temperature column
  double file_time_offset_s = 0.0;    // s, the file's time at the first loaded row
  int first_row = 0;                  // 1-based data rows of the file that hold the discharge
  int last_row = 0;
  bool sign_flipped = false;        // the file wrote discharge current as negative
  double rest_temperature_c = 0.0;  // C, at the last row before the load (or the first row); valid with
                                    // a temperature column
  // s, how long before t = 0 the load most likely began: half the gap to the last row before the load (0
  // when the file starts under load). The simulation starts there, so its first row is not a rested cell.
  double load_lead_s = 0.0;
  // V, the rested cell's voltage at the last row before the load; NaN when the file starts under load. It
  // pins the open-circuit voltage at the start, so the drop under load tells the resistance apart from it.
  double rest_voltage_v = std::numeric_limits<double>::quiet_NaN();

  [[nodiscard]] bool hasTemperature() const { return !temperature_c.empty(); }
  [[nodiscard]] std::size_t size() const { return t_s.size(); }
};

}  // namespace pdm
