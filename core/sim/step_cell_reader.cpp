// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/step_cell_reader.h"

#include <algorithm>

#include "sim/flight_dynamics.h"
#include "sim/state_indices.h"

namespace pdm {

StepCellReader::StepCellReader(Integrator& integrator, OdeSystem& system, NoiseOffset& offset,
                               const VehicleModel& model)
    : integrator_(integrator),
      system_(system),
      offset_(offset),
      model_(model),
      g_checked_(static_cast<std::size_t>(system.rootCount())),
      g_(static_cast<std::size_t>(system.rootCount())),
      u_(static_cast<std::size_t>(integrator.size())) {
  margin_implies_safe_limits_ = positiveMarginMeansWithinLimits(model) && system.rootCount() == kRootCount;
}

void StepCellReader::checkpoint(double t_s) {
  system_.roots(t_s, integrator_.state(), g_.data());
  setChecked(g_);
  t_checked_ = t_s;
  checked_ = true;
}

void StepCellReader::setChecked(const std::vector<double>& g) {
  g_checked_ = g;
  checked_limits_safe_ = true;
  for (int i = 0; i < kRootCount; ++i)
    if (i != kRootTarget && g[static_cast<std::size_t>(i)] < 0.0) checked_limits_safe_ = false;
}

StepCellReader::Event StepCellReader::locate(double t_lo, double t_hi, const std::vector<double>& g_lo) {
  std::vector<double> u(static_cast<std::size_t>(integrator_.size())), g(g_lo.size());
  auto crossedBy = [&](double t) {
    integrator_.interpolate(t, u.data());
    system_.roots(t, u.data(), g.data());
    for (std::size_t i = 0; i < g.size(); ++i)
      if ((g_lo[i] < 0.0) != (g[i] < 0.0)) return true;
    return false;
  };
  // Bisection to 1e-9 s (at most 30 halvings of a cell): CVODE's own root tolerance is finer, but a
  // failure time is reported to far coarser precision.
  double lo = t_lo, hi = t_hi;
  while (hi - lo > kTimeEps) {
    const double mid = 0.5 * (lo + hi);
    (crossedBy(mid) ? hi : lo) = mid;
  }
  crossedBy(hi);
  Event e{hi, std::vector<int>(g.size(), 0)};
  for (std::size_t i = 0; i < g.size(); ++i)
    if ((g_lo[i] < 0.0) != (g[i] < 0.0)) e.roots[i] = g[i] > g_lo[i] ? 1 : -1;
  return e;
}

void StepCellReader::readInto(double t_s, const double* u, VehicleState& s) {
  std::array<double, kStateSize> y;
  const double margin = stateAt(t_s, u, y.data());
  store(t_s, y.data(), margin, s);
}

void StepCellReader::store(double t_s, const double* y, double margin, VehicleState& s) {
  s.t_s = t_s;
  s.setContinuous(y);
  s.min_margin = std::min(s.min_margin, margin);
}

double StepCellReader::stateAt(double t_s, const double* u, double* y) {
  std::copy(u, u + kStateSize, y);
  offset_.apply(t_s, y, +1.0);
  return marginIndex(model_, y);
}

}  // namespace pdm
