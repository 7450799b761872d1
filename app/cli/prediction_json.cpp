// SPDX-License-Identifier: GPL-3.0-or-later
#include "prediction_json.h"

#include "io/number_text.h"

namespace pdm::cli {
namespace {

using J = nlohmann::ordered_json;

J summaryJson(const Summary& s) { return {{"mean", s.mean}, {"p5", s.p5}, {"p50", s.p50}, {"p95", s.p95}}; }

template <typename T>
J orNull(const std::optional<T>& v) {
  return v ? J(*v) : J(nullptr);
}

}  // namespace

J predictionJson(const PredictionSummary& p) {
  J j;
  j["method"] = p.method;
  j["samples"] = p.samples;
  j["seed"] = p.seed;
  j["risk"] = p.risk;
  j["failures"] = orNull(p.failures);
  j["allowed"] = orNull(p.allowed);
  j["p_failure"] = orNull(p.p_failure);
  j["p_failure_upper"] = orNull(p.p_failure_upper);
  if (p.method == "mc") {
    J reasons = J::object();
    for (const auto& [reason, count] : p.failure_reasons) reasons[reason] = count;
    j["failure_reasons"] = reasons;
  } else {
    j["failure_reasons"] = nullptr;
  }
  j["reward"] = summaryJson(p.reward);
  j["reward_collected"] = summaryJson(p.reward_collected);
  j["soc_end"] = summaryJson(p.soc_end);
  j["max_motor_temp_c"] = summaryJson(p.max_motor_temp_c);
  j["duration_s"] = summaryJson(p.duration_s);
  j["energy_index_end"] = summaryJson(p.energy_index_end);
  j["health_index_end"] = summaryJson(p.health_index_end);
  j["margin"] = summaryJson(p.margin);
  j["failure_time_s"] = p.failure_time_s ? summaryJson(*p.failure_time_s) : J(nullptr);
  j["wall_s"] = p.wall_s;
  j["threads"] = p.threads;
  return j;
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
