// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/heading_sector_matrix.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planning/battery_energy_budget.h"
#include "planning/heading_leg_bound.h"

namespace pdm {
namespace {

HeadingSectorCosts::Leg legInto(const HeadingInterval& arrival, int sectors, double cost) {
  const SectorSpan span = sectorsMet(arrival, sectors);
  return {cost, static_cast<std::uint16_t>(span.first), static_cast<std::uint16_t>(span.count)};
}

}  // namespace

std::optional<HeadingSectorCosts> headingSectorMatrix(const ReplanningProblem& problem,
                                                      const LegCostBound& legs, int sectors,
                                                      WorkerPool* pool) {
  if (sectors < 1 || !legs.calm()) return std::nullopt;
  const HeadingLegBound headings(problem, legs, pool);
  const auto& wps = problem.scenario.waypoints;
  auto index = [&](int id) {  // into scenario.waypoints, as HeadingLegBound names them
    return static_cast<std::size_t>(
        std::find_if(wps.begin(), wps.end(), [id](const Waypoint& w) { return w.id == id; }) - wps.begin());
  };
  HeadingSectorCosts out;
  out.sectors = sectors;
  out.from_ids = problem.candidates;
  out.to_ids = problem.candidates;
  // HeadingLegBound samples the legs into candidates and home; other terminals (a rally point's landing
  // target) are left to the heading-free bounds.
  if (index(problem.home_id) < wps.size() && std::find(problem.terminals.begin(), problem.terminals.end(),
                                                       problem.home_id) != problem.terminals.end())
    out.to_ids.push_back(problem.home_id);
  const std::size_t m = out.from_ids.size(), t = out.to_ids.size();
  std::vector<std::size_t> to_index(t);
  for (std::size_t j = 0; j < t; ++j) to_index[j] = index(out.to_ids[j]);
  const double width = 2.0 * std::numbers::pi / sectors;
  const BatteryEnergyBudget battery(problem.model->battery(), problem.start.battery.q_b);
  const double v_max = battery.maxVoltage(problem.start.battery.q_b);
  out.from_start.resize(t);
  for (std::size_t j = 0; j < t; ++j) {
    const Waypoint& to = wps[to_index[j]];
    const LegCost c = legs.fromState(problem.start, to, v_max);
    if (c.flyable)
      out.from_start[j] = legInto(headings.arrivalFromState(problem.start, to), sectors, c.energy_j);
  }
  out.legs.resize(m * static_cast<std::size_t>(sectors) * t);
  auto fill = [&](std::size_t i) {
    const std::size_t ai = index(out.from_ids[i]);
    for (std::size_t j = 0; j < t; ++j) {
      if (to_index[j] == ai) continue;
      for (int s = 0; s < sectors; ++s) {
        const HeadingInterval in{s * width, (s + 1) * width};
        const double e = headings.energy(ai, in, to_index[j]);
        if (!std::isfinite(e)) continue;  // no heading of the sector flies the leg
        out.legs[(i * static_cast<std::size_t>(sectors) + static_cast<std::size_t>(s)) * t + j] =
            legInto(headings.arrival(ai, in, to_index[j]), sectors, e);
      }
    }
  };
  if (pool != nullptr)
    pool->parallelFor(m, fill);
  else
    for (std::size_t i = 0; i < m; ++i) fill(i);
  return out;
}

}  // namespace pdm
