// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small replanning problems for the property tests of the exact planner and its bounds: random scenarios of
// 5-7 waypoints with the bundled vehicle, the same with a motor of three times the thermal inertia (more
// routes feasible, energy binding more often), one whose fault is still to come when the search starts,
// and paper-07. The bounds must hold for any vehicle, not just the calibrated one.
#include <memory>
#include <string>
#include <vector>

#include "mission/replanning_problem.h"
#include "io/scenario_generator.h"
#include "support/test_scenarios.h"

namespace pdm::test {

struct NamedProblem {
  std::string label;
  std::shared_ptr<const ReplanningProblem> problem;
};

inline Scenario randomScenario(int waypoints, std::uint64_t seed) {
  GeneratorOptions o;
  o.waypoints = waypoints;
  o.seed = seed;
  return generateScenario(o);
}

inline std::vector<NamedProblem> smallProblems() {
  std::vector<NamedProblem> out;
  auto add = [&](std::string label, const Scenario& s) {
    out.push_back({std::move(label), buildReplanningProblem(s)});
  };
  for (const auto& [n, seed] : {std::pair{5, 2}, {6, 2}, {7, 1}, {7, 2}})
    add("random " + std::to_string(n) + " wp seed " + std::to_string(seed), randomScenario(n, seed));
  for (const auto& [n, seed] : {std::pair{6, 4}, {7, 2}, {7, 4}, {7, 8}}) {
    Scenario s = randomScenario(n, seed);
    s.vehicle.motor_thermal_inertia_j_per_k *= 3.0;
    add("random " + std::to_string(n) + " wp seed " + std::to_string(seed) + ", cool motor", s);
  }
  {
    // Forced convection (h grows with airspeed): the heat bounds must take the fastest air's cooling.
    Scenario s = randomScenario(7, 2);
    s.vehicle.motor_cooling_speed_exponent = 1.0;
    add("random 7 wp seed 2, forced convection", s);
  }
  {
    // The initial route 1, 2, 1 ends before the fault's time: the search starts healthy from take-off and
    // the motor fails during the routes it tries.
    Scenario s = randomScenario(6, 2);
    s.initial_route = {1, 2, 1};
    s.faults[0].onset.kind = FaultOnset::Kind::Time;
    s.faults[0].onset.time_s = 600.0;
    add("random 6 wp seed 2, fault still to come", s);
  }
  add("paper-07wp", bundledScenario("paper-07wp"));
  return out;
}

// Healthy missions planned before take-off (docs/planning.md section 8) where energy binds: 7 waypoints spread
// over a 28 km box, so that the best route leaves some out.
inline Scenario healthyScenario(int waypoints, std::uint64_t seed, double half_extent_m = 14000.0) {
  GeneratorOptions o;
  o.waypoints = waypoints;
  o.seed = seed;
  o.healthy = true;
  o.half_extent_m = half_extent_m;
  return generateScenario(o);
}

inline std::vector<NamedProblem> healthyProblems() {
  std::vector<NamedProblem> out;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u})
    out.push_back({"healthy 7 wp seed " + std::to_string(seed), buildReplanningProblem(healthyScenario(7, seed))});
  return out;
}

}  // namespace pdm::test
