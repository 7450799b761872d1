// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/trajectory_csv.h"

#include <charconv>
#include <string>

namespace pdm {
namespace {

// Shortest round-trip text of a double, independent of the C and C++ locales.
void put(std::string& line, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  line.append(buf, r.ptr);
  line.push_back(',');
}

}  // namespace

void writeTrajectoryCsv(const Trajectory& trajectory, std::ostream& out) {
  out << kTrajectoryCsvHeader << '\n';
  std::string line;
  for (const TrajectorySample& s : trajectory.samples) {
    line.clear();
    for (double v : {s.t_s, s.x_m, s.y_m, s.z_m, s.airspeed_mps, s.heading_deg, s.gamma_deg, s.bank_deg, s.lift_n,
                     s.drag_n, s.thrust_n, s.current_a, s.voltage_v, s.soc, s.battery_temp_c, s.motor1_temp_c,
                     s.motor2_temp_c, s.energy_index, s.health_index})
      put(line, v);
    line += std::to_string(s.segment);
    out << line << '\n';
  }
}

}  // namespace pdm
