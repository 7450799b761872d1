// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/leg_energy_matrix.h"

#include "planning/battery_energy_budget.h"

namespace pdm {

LegCostMatrix legEnergyMatrix(const ReplanningProblem& problem) {
  return legEnergyMatrix(problem, LegCostBound(problem));
}

LegCostMatrix legEnergyMatrix(const ReplanningProblem& problem, const LegCostBound& legs) {
  const auto& wps = problem.scenario.waypoints;
  const std::size_t rows = wps.size() + 1;
  std::vector<int> ids;
  for (const Waypoint& w : wps) ids.push_back(w.id);
  const BatteryEnergyBudget battery(problem.model->battery(), problem.start.battery.q_b);
  const double v = battery.maxVoltage(problem.start.battery.q_b);
  std::vector<double> joules(rows * rows, 0.0);
  for (std::size_t j = 0; j < wps.size(); ++j) {
    const LegCost first = legs.fromState(problem.start, wps[j], v);
    joules[j + 1] = first.flyable ? first.energy_j : 0.0;
    for (std::size_t i = 0; i < wps.size(); ++i)
      if (i != j) joules[(i + 1) * rows + j + 1] = legs.cost(legs.profileBetween(wps[i], wps[j]), v).energy_j;
  }
  return LegCostMatrix(ids, std::move(joules));
}

}  // namespace pdm
