// SPDX-License-Identifier: GPL-3.0-or-later
#include "identification/discharge_prediction.h"

#include <algorithm>
#include <cmath>

#include "identification/cell_fit.h"
#include "sim/profile_discharge.h"

namespace pdm {
namespace {

constexpr double kExtensionStep_s = 5.0;  // rows of the extension past the file's end
constexpr double kExtensionFactor = 1.0;  // the extension runs this many file durations at most
constexpr double kPlotDepth = 5.0;        // VDropoffs below VEOD where the predicted curve ends

}  // namespace

std::optional<double> firstCrossingBelow(const std::vector<double>& t, const std::vector<double>& v,
                                         double level) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i] < level && v[i - 1] >= level)
      return t[i - 1] + (t[i] - t[i - 1]) * (v[i - 1] - level) / (v[i - 1] - v[i]);
  return std::nullopt;
}

DischargeComparison compareDischarge(const BatteryCellFile& cell, const MeasuredDischarge& d, double level_v,
                                     double rtol) {
  DischargeComparison c;
  // The simulation's own axis: 0 where the load began, the file's rows load_lead_s later.
  std::vector<double> t, i;
  const std::size_t offset = d.load_lead_s > 0.0 ? 1 : 0;
  if (offset) {
    t.push_back(0.0);
    i.push_back(d.current_a.front());
  }
  for (std::size_t k = 0; k < d.size(); ++k) {
    t.push_back(d.t_s[k] + d.load_lead_s);
    i.push_back(d.current_a[k]);
  }
  const double end = t.back();
  for (double x = end + kExtensionStep_s; x <= end * (1.0 + kExtensionFactor); x += kExtensionStep_s) {
    t.push_back(x);
    i.push_back(d.current_a.back());
  }
  ProfileDischargeOptions o;
  o.rtol = rtol;
  o.max_step_s = 60.0;
  o.initial_soc = cell.initial_soc;
  const ProfileDischargeResult r = simulateProfileDischarge(cell.params, t, i, o);
  // A run that leaves the model's domain past the measurement still answers for the measured rows.
  const std::size_t got = r.voltage_v.size();
  if (got < d.size() + offset) return c;
  std::vector<double> measured_t;
  for (std::size_t k = 0; k < d.size(); ++k) measured_t.push_back(d.t_s[k] + d.load_lead_s);
  // The rows where both curves are still above the cut-off, from the second loaded row: past the first to
  // cross, the time error tells the story (and past its charge the model's voltage has no meaning).
  const double veod = cell.params.VEOD;
  double sq = 0.0;
  for (std::size_t k = 1; k < d.size() && d.voltage_v[k] >= veod && r.voltage_v[k + offset] >= veod; ++k) {
    sq += std::pow(r.voltage_v[k + offset] - d.voltage_v[k], 2);
    ++c.rows;
  }
  c.rmse_mv = c.rows > 0 ? 1000.0 * std::sqrt(sq / c.rows) : 0.0;
  c.measured_time_s = firstCrossingBelow(measured_t, d.voltage_v, level_v);
  c.t_s.assign(t.begin() + static_cast<long>(offset), t.begin() + static_cast<long>(got));
  c.predicted_v.assign(r.voltage_v.begin() + static_cast<long>(offset), r.voltage_v.end());
  c.predicted_time_s = firstCrossingBelow(c.t_s, c.predicted_v, level_v);
  // The curve ends a little below the cut-off: past its charge the model's voltage dives without meaning.
  const double floor_v = veod - kPlotDepth * cell.params.VDropoff;
  std::size_t keep = 0;
  while (keep < c.predicted_v.size() && c.predicted_v[keep] >= floor_v) ++keep;
  c.t_s.resize(std::min(c.t_s.size(), keep + 1));
  c.predicted_v.resize(c.t_s.size());
  c.ok = true;
  return c;
}

}  // namespace pdm
