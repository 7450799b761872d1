// SPDX-License-Identifier: GPL-3.0-or-later
#include "prediction_json.h"

#include "io/number_text.h"
#include "io/prediction_json.h"

namespace pdm::cli {

nlohmann::ordered_json predictionJson(const PredictionSummary& p) {
  return pdm::predictionJson(p, predictionMethodName(p.method));
}

void writeBandedCurvesCsv(const BandedCurves& c, std::ostream& out) {
  out << "t_s";
  for (std::size_t q = 0; q < kBandQuantities; ++q) {
    const std::string name(bandQuantityName(static_cast<BandQuantity>(q)));
    out << ',' << name << "_p5," << name << "_p50," << name << "_p95," << name << "_mean";
  }
  out << ",alive_fraction\n";
  for (std::size_t k = 0; k < c.t_s.size(); ++k) {
    out << shortestNumber(c.t_s[k]);
    for (const Band& b : c.bands)
      out << ',' << shortestNumber(b.p5[k]) << ',' << shortestNumber(b.p50[k]) << ',' << shortestNumber(b.p95[k]) << ','
          << shortestNumber(b.mean[k]);
    out << ',' << shortestNumber(c.alive_fraction[k]) << '\n';
  }
}

}  // namespace pdm::cli
