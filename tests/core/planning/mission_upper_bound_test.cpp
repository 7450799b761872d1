// SPDX-License-Identifier: GPL-3.0-or-later
// The mission certificate (planning/mission_upper_bound.h): on the kinematic rung, whose leg costs are exact,
// the completed search gives the orienteering optimum an independent Held-Karp dynamic programme finds; on
// the simulator it is never below the best route brute force finds (healthy missions where energy binds,
// and after a fault, where heat binds and the energy-only relaxation is loose but must still hold), and never
// below exact's proven optimum of a bundled 15-waypoint mission.
#include "planning/mission_upper_bound.h"

#include <gtest/gtest.h>

#include <cmath>

#include "brute_force.h"
#include "planning/flight_model_factory.h"
#include "small_problems.h"
#include "support/random_orienteering_scenario.h"

namespace pdm {
namespace {

MissionUpperBound certify(const std::shared_ptr<const ReplanningProblem>& problem, double floor = -INFINITY) {
  MissionBoundOptions o;
  o.floor = floor;
  o.node_limit = 100000;
  return missionUpperBound(*problem, *makeFlightModel(problem), o);
}

}  // namespace

TEST(MissionUpperBound, OnTheKinematicRungTheCompletedSearchIsTheOptimum) {
  int cases = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
    for (int end_id : {1, 12}) {
      for (double budget : {120.0, 220.0}) {
        SCOPED_TRACE("seed " + std::to_string(seed) + ", end " + std::to_string(end_id) + ", budget " +
                     std::to_string(budget));
        const Scenario s = test::randomOrienteeringScenario(12, end_id, budget, seed);
        const double optimum = test::kinematicOptimum(s);
        const MissionUpperBound b = certify(buildReplanningProblem(s));
        ASSERT_TRUE(b.complete);
        EXPECT_DOUBLE_EQ(b.bound, optimum);
        EXPECT_GE(b.root_bound, b.bound);
        // Given the optimum as the floor, the search proves nothing beats it.
        const MissionUpperBound proof = certify(buildReplanningProblem(s), optimum);
        EXPECT_TRUE(proof.complete);
        EXPECT_DOUBLE_EQ(proof.bound, optimum);
        ++cases;
      }
    }
  EXPECT_EQ(cases, 24);
}

TEST(MissionUpperBound, NeverBelowTheBestRouteThatFliesOnTheSimulator) {
  std::vector<test::NamedProblem> problems = test::healthyProblems();
  for (const test::NamedProblem& p : test::smallProblems()) problems.push_back(p);
  for (const test::NamedProblem& p : problems) {
    SCOPED_TRACE(p.label);
    const test::BruteForceResult best = test::bruteForce(p.problem);
    const MissionUpperBound b = certify(p.problem);
    EXPECT_GE(b.bound, best.best_reward);
    EXPECT_GE(b.root_bound, b.bound);
  }
}

TEST(MissionUpperBound, NeverBelowExactsProvenOptimumOfABundledMission) {
  // docs/benchmarks.md: exact proves 803 the optimum of preflight-15wp-s1.
  const auto problem = buildReplanningProblem(test::bundledScenario("preflight-15wp-s1"));
  const MissionUpperBound b = certify(problem, 803.0);
  EXPECT_GE(b.bound, 803.0);
  EXPECT_GE(b.root_bound, b.bound);
}

}  // namespace pdm
