// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop_statistics.h"

#include <algorithm>
#include <cmath>

#include "uncertainty/sample_statistics.h"

namespace pdm {

ModeStatistics modeStatistics(const std::string& mode, const std::vector<FlightResult>& flights) {
  ModeStatistics m;
  m.mode = mode;
  m.runs = static_cast<int>(flights.size());
  double reward = 0.0, replans = 0.0;
  for (const FlightResult& f : flights) {
    m.home += f.home() ? 1 : 0;
    reward += f.reward;
    replans += static_cast<double>(f.replans.size());
  }
  if (m.runs > 0) {
    m.p_home = static_cast<double>(m.home) / m.runs;
    m.p_home_lower = m.home > 0 ? clopperPearsonLower(m.home, m.runs) : 0.0;
    m.reward_mean = reward / m.runs;
    m.replans_per_flight = replans / m.runs;
  }
  return m;
}

DetectionStatistics detectionStatistics(const std::vector<FlightResult>& faulty,
                                        const std::vector<FlightResult>& healthy) {
  DetectionStatistics d;
  d.faulty_flights = static_cast<int>(faulty.size());
  std::vector<double> delays, eff;
  int right = 0;
  double soc = 0.0;
  for (const FlightResult& f : faulty) {
    soc += f.soc_rmse;
    if (!f.detection_delay_s) continue;
    delays.push_back(*f.detection_delay_s);
    right += f.isolated_correctly ? 1 : 0;
    if (f.efficiency_error) eff.push_back(std::abs(*f.efficiency_error));
  }
  d.detected = static_cast<int>(delays.size());
  if (!delays.empty()) {
    std::sort(delays.begin(), delays.end());
    d.delay_p50_s = quantileOfSorted(delays, 0.5);
    d.delay_p95_s = quantileOfSorted(delays, 0.95);
    d.delay_max_s = delays.back();
    d.isolation_accuracy = static_cast<double>(right) / d.detected;
  }
  if (!eff.empty()) {
    double sum = 0.0;
    for (double e : eff) sum += e;
    d.efficiency_abs_error_mean = sum / static_cast<double>(eff.size());
  }
  if (!faulty.empty()) d.soc_rmse_mean = soc / static_cast<double>(faulty.size());
  d.healthy_flights = static_cast<int>(healthy.size());
  for (const FlightResult& f : healthy) {
    d.false_alarms += static_cast<int>(f.detections.size());
    d.healthy_hours += f.duration_s / 3600.0;
  }
  return d;
}

}  // namespace pdm
