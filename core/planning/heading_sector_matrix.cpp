// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/heading_sector_matrix.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planning/battery_energy_budget.h"
#include "planning/heading_leg_bound.h"
#include "planning/leg_cost_bound.h"

namespace pdm {
namespace {

// The sectors of width `width` an interval of headings meets: the first (mod q) and how many.
HeadingSectorCosts::Leg covering(const HeadingInterval& in, double width, int q, double cost) {
  HeadingSectorCosts::Leg leg;
  leg.cost = cost;
  if (in.any()) {
    leg.count = static_cast<std::uint16_t>(q);
    return leg;
  }
  const double lo = std::floor(in.lo_rad / width), hi = std::ceil(in.hi_rad / width);
  leg.count = static_cast<std::uint16_t>(std::clamp(hi - lo, 1.0, static_cast<double>(q)));
  leg.first = static_cast<std::uint16_t>(((static_cast<long>(lo) % q) + q) % q);
  return leg;
}

}  // namespace

std::optional<HeadingSectorCosts> headingSectorMatrix(const ReplanningProblem& problem, int sectors,
                                                      WorkerPool* pool) {
  const LegCostBound legs(problem);
  if (sectors < 1 || !legs.calm()) return std::nullopt;
  const HeadingLegBound headings(problem, legs, pool);
  const auto& wps = problem.scenario.waypoints;
  auto index = [&](int id) {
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
  const double width = 2.0 * std::numbers::pi / sectors;
  const BatteryEnergyBudget battery(problem.model->battery(), problem.start.battery.q_b);
  const double v_max = battery.maxVoltage(problem.start.battery.q_b);
  out.from_start.resize(t);
  for (std::size_t j = 0; j < t; ++j) {
    const Waypoint& to = problem.waypoint(out.to_ids[j]);
    const LegCost c = legs.fromState(problem.start, to, v_max);
    if (c.flyable)
      out.from_start[j] = covering(headings.arrivalFromState(problem.start, to), width, sectors, c.energy_j);
  }
  out.legs.resize(m * static_cast<std::size_t>(sectors) * t);
  auto fill = [&](std::size_t i) {
    const Waypoint& a = problem.waypoint(out.from_ids[i]);
    const std::size_t ai = index(a.id);
    for (std::size_t j = 0; j < t; ++j) {
      if (out.to_ids[j] == a.id) continue;
      const Waypoint& b = problem.waypoint(out.to_ids[j]);
      const std::size_t bi = index(b.id);
      const double heading_free = legs.cost(legs.profileBetween(a, b), v_max).energy_j;
      for (int s = 0; s < sectors; ++s) {
        const HeadingInterval in{s * width, (s + 1) * width};
        const double e = headings.energy(ai, in, bi);
        if (!std::isfinite(e)) continue;  // no heading of the sector flies the leg
        out.legs[(i * static_cast<std::size_t>(sectors) + static_cast<std::size_t>(s)) * t + j] =
            covering(headings.arrival(ai, in, bi), width, sectors, std::max(e, heading_free));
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
