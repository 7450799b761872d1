// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/banded_curves.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "uncertainty/sample_statistics.h"

namespace pdm {

std::string_view bandQuantityName(BandQuantity q) {
  switch (q) {
    case BandQuantity::Soc: return "soc";
    case BandQuantity::Voltage: return "voltage_v";
    case BandQuantity::BatteryTemp: return "battery_temp_c";
    case BandQuantity::Motor1Temp: return "motor1_temp_c";
    case BandQuantity::Motor2Temp: return "motor2_temp_c";
    case BandQuantity::EnergyIndex: return "energy_index";
    case BandQuantity::HealthIndex: return "health_index";
    case BandQuantity::Count: break;
  }
  return "";
}

double bandValue(const TrajectorySample& s, BandQuantity q) {
  switch (q) {
    case BandQuantity::Soc: return s.soc;
    case BandQuantity::Voltage: return s.voltage_v;
    case BandQuantity::BatteryTemp: return s.battery_temp_c;
    case BandQuantity::Motor1Temp: return s.motor1_temp_c;
    case BandQuantity::Motor2Temp: return s.motor2_temp_c;
    case BandQuantity::EnergyIndex: return s.energy_index;
    case BandQuantity::HealthIndex: return s.health_index;
    case BandQuantity::Count: break;
  }
  return 0.0;
}

BandedCurves bandedCurves(const std::vector<SampleTrack>& tracks, double t0_s, double dt_s,
                          const std::vector<double>& quantiles) {
  BandedCurves c;
  c.quantiles = quantiles;
  for (Band& b : c.bands) b.quantiles.resize(quantiles.size());
  double t_end = t0_s;
  for (const SampleTrack& tr : tracks)
    if (!tr.trajectory.samples.empty()) t_end = std::max(t_end, tr.trajectory.samples.back().t_s);
  const auto steps = static_cast<std::size_t>(std::ceil((t_end - t0_s) / dt_s - 1e-9));
  for (std::size_t k = 0; k <= steps; ++k) c.t_s.push_back(std::min(t_end, t0_s + static_cast<double>(k) * dt_s));
  const std::size_t n = tracks.size();
  std::vector<std::size_t> cursor(n, 0);
  std::array<std::vector<double>, kBandQuantities> at;
  for (auto& v : at) v.resize(n);
  for (const double t : c.t_s) {
    std::size_t alive = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& samples = tracks[i].trajectory.samples;
      // The last recorded sample at or before t: after its end a sample holds its last value.
      std::size_t& j = cursor[i];
      while (j + 1 < samples.size() && samples[j + 1].t_s <= t + 1e-9) ++j;
      for (std::size_t q = 0; q < kBandQuantities; ++q)
        at[q][i] = samples.empty() ? 0.0 : bandValue(samples[j], static_cast<BandQuantity>(q));
      if (!(tracks[i].failed && tracks[i].failure_time_s <= t + 1e-9)) ++alive;
    }
    c.alive_fraction.push_back(n ? static_cast<double>(alive) / static_cast<double>(n) : 1.0);
    for (std::size_t q = 0; q < kBandQuantities; ++q) {
      std::vector<double>& values = at[q];
      Band& b = c.bands[q];
      if (values.empty()) {
        for (auto* v : {&b.p5, &b.p50, &b.p95, &b.mean}) v->push_back(0.0);
        for (auto& v : b.quantiles) v.push_back(0.0);
        continue;
      }
      std::sort(values.begin(), values.end());
      b.p5.push_back(quantileOfSorted(values, 0.05));
      b.p50.push_back(quantileOfSorted(values, 0.50));
      b.p95.push_back(quantileOfSorted(values, 0.95));
      b.mean.push_back(std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size()));
      for (std::size_t j = 0; j < quantiles.size(); ++j) b.quantiles[j].push_back(quantileOfSorted(values, quantiles[j]));
    }
  }
  return c;
}

}  // namespace pdm
