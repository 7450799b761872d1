// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/leg_csv.h"

#include <string>

#include "io/number_text.h"

namespace pdm {

void writeLegCsv(const std::vector<LegRow>& rows, std::ostream& out) {
  out << kLegCsvHeader << '\n';
  std::string line;
  auto optional = [&line](const std::optional<double>& v) {
    if (v) line += shortestNumber(*v);
  };
  for (const LegRow& r : rows) {
    line.clear();
    if (r.from_id) line += integerText(*r.from_id);
    line += ',' + integerText(r.to_id) + ',' + shortestNumber(r.duration_s) + ',' +
            shortestNumber(r.energy_wh) + ',';
    optional(r.soc_arrival);
    line += ',';
    optional(r.motor_temp_arrival_c);
    line += ',' + shortestNumber(r.margin);
    out << line << '\n';
  }
}

}  // namespace pdm
