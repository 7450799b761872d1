// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A random kinematic orienteering scenario for the tests of the kinematic rung and the bounds built on it:
// n points in a 100 x 100 square with integer scores 1..9 (the start's 0), EUC_2D lengths, a path from
// point 1 to `end_id` (1: a cycle) within `budget`. The same seed gives the same instance. And the optimum
// of such a scenario by exhaustive search (support/held_karp.h).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mission/point_distance.h"
#include "mission/scenario.h"
#include "mission/seeded_random.h"
#include "support/held_karp.h"

namespace pdm::test {

inline Scenario randomOrienteeringScenario(int n, int end_id, double budget, std::uint64_t seed) {
  SeededRandom rng(seed);
  Scenario s;
  s.name = "random OP";
  s.vehicle_ref = "kinematic";
  for (int i = 1; i <= n; ++i) {
    Waypoint w;
    w.id = i;
    w.x_m = std::floor(rng.uniform(0.0, 100.0));
    w.y_m = std::floor(rng.uniform(0.0, 100.0));
    w.reward = i == 1 ? 0.0 : static_cast<double>(rng.uniformInt(1, 9));
    s.waypoints.push_back(w);
  }
  KinematicSettings k;
  k.distance = DistanceKind::Euc2d;
  k.budget = budget;
  k.end_id = end_id;
  s.kinematic = k;
  s.initial_route = {1, end_id};
  return s;
}

inline double kinematicOptimum(const Scenario& s) {
  std::vector<double> reward;
  for (const Waypoint& w : s.waypoints) reward.push_back(w.reward);
  return heldKarpOptimum(legLengthTable(s), reward, static_cast<std::size_t>(s.kinematic->end_id - 1),
                         s.kinematic->budget);
}

}  // namespace pdm::test
