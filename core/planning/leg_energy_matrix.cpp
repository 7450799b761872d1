// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/leg_energy_matrix.h"

#include <algorithm>

#include "planning/battery_energy_budget.h"
#include "planning/leg_cost_bound.h"

namespace pdm {

LegEnergyMatrix::LegEnergyMatrix(const ReplanningProblem& problem) {
  const auto& wps = problem.scenario.waypoints;
  rows_ = wps.size() + 1;
  int max_id = 0;
  for (const Waypoint& w : wps) max_id = std::max(max_id, w.id);
  slot_.assign(static_cast<std::size_t>(std::max(0, max_id)) + 1, rows_);
  for (std::size_t i = 0; i < wps.size(); ++i)
    if (wps[i].id >= 0) slot_[static_cast<std::size_t>(wps[i].id)] = i + 1;
  const LegCostBound legs(problem);
  const BatteryEnergyBudget battery(problem.model->battery(), problem.start.battery.q_b);
  const double v = battery.maxVoltage(problem.start.battery.q_b);
  joules_.assign(rows_ * rows_, 0.0);
  for (std::size_t j = 0; j < wps.size(); ++j) {
    const LegCost first = legs.fromState(problem.start, wps[j], v);
    joules_[j + 1] = first.flyable ? first.energy_j : 0.0;
    for (std::size_t i = 0; i < wps.size(); ++i)
      if (i != j)
        joules_[(i + 1) * rows_ + j + 1] = legs.cost(legs.profileBetween(wps[i], wps[j]), v).energy_j;
  }
}

}  // namespace pdm
