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

MissionUpperBound certify(const std::shared_ptr<const ReplanningProblem>& problem, double floor = -INFINITY,
                          std::size_t pricing_from_nodes = MissionBoundOptions().pricing_from_nodes) {
  MissionBoundOptions o;
  o.floor = floor;
  o.node_limit = 100000;
  o.pricing_from_nodes = pricing_from_nodes;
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

// The same with the LP priced from its first node: the completed search is still the Held-Karp optimum.
TEST(MissionUpperBound, PricedOnTheKinematicRungTheCompletedSearchIsTheOptimum) {
  for (std::uint64_t seed = 7; seed <= 10; ++seed)
    for (int end_id : {1, 12}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", end " + std::to_string(end_id));
      const Scenario s = test::randomOrienteeringScenario(12, end_id, 200.0, seed);
      const double optimum = test::kinematicOptimum(s);
      const MissionUpperBound b = certify(buildReplanningProblem(s), -INFINITY, 0);
      EXPECT_TRUE(b.priced);
      ASSERT_TRUE(b.complete);
      EXPECT_DOUBLE_EQ(b.bound, optimum);
      const MissionUpperBound proof = certify(buildReplanningProblem(s), optimum, 0);
      EXPECT_TRUE(proof.complete);
      EXPECT_DOUBLE_EQ(proof.bound, optimum);
    }
}

// Priced from the first node (docs/planning.md section 13), on the simulator rung's leg bounds: the
// completed search, the root alone and a search stopped after the root's first LP solve (most arcs then
// have no column) all stay above the best route that flies.
TEST(MissionUpperBound, PricedItStillBoundsTheBestRouteThatFlies) {
  std::vector<test::NamedProblem> problems = test::healthyProblems();
  for (const test::NamedProblem& p : test::smallProblems()) problems.push_back(p);
  for (const test::NamedProblem& p : problems) {
    SCOPED_TRACE(p.label);
    const test::BruteForceResult best = test::bruteForce(p.problem);
    MissionBoundOptions o;
    o.node_limit = 100000;
    o.pricing_from_nodes = 0;
    const MissionUpperBound whole = missionUpperBound(*p.problem, *makeFlightModel(p.problem), o);
    EXPECT_TRUE(whole.priced);
    EXPECT_TRUE(whole.root_converged);
    EXPECT_GE(whole.bound, best.best_reward);
    o.stop_requested = [] { return true; };
    const MissionUpperBound cut_short = missionUpperBound(*p.problem, *makeFlightModel(p.problem), o);
    EXPECT_FALSE(cut_short.root_converged);
    EXPECT_EQ(cut_short.nodes, 1);
    EXPECT_GE(cut_short.bound, best.best_reward);
    EXPECT_GE(cut_short.bound, whole.bound - 1e-6) << "a search cut short is never tighter";
    // Started with the best route's arcs as well (MissionBoundOptions::known_route): still a bound.
    o.known_route = best.best_route;
    const MissionUpperBound seeded = missionUpperBound(*p.problem, *makeFlightModel(p.problem), o);
    EXPECT_GE(seeded.bound, best.best_reward);
  }
}

TEST(MissionUpperBound, NeverBelowExactsProvenOptimumOfABundledMission) {
  // docs/benchmarks.md: exact proves 803 the optimum of preflight-15wp-s1.
  const auto problem = buildReplanningProblem(test::bundledScenario("preflight-15wp-s1"));
  const MissionUpperBound b = certify(problem, 803.0);
  EXPECT_GE(b.bound, 803.0);
  EXPECT_GE(b.root_bound, b.bound);
}

// With heading sectors (MissionBoundOptions::heading_sectors, docs/planning.md section 17): on the small
// simulator missions the bound still holds for the best route brute force finds, and where both searches
// complete the sectors' integer optimum is no larger than the heading-free one's (each sector path is a
// heading-free path costing no less); on the kinematic rung, whose costs know no heading, nothing changes.
TEST(MissionUpperBound, WithHeadingSectorsItStillBoundsTheBestRouteThatFlies) {
  std::vector<test::NamedProblem> problems = test::healthyProblems();
  for (const test::NamedProblem& p : test::smallProblems()) problems.push_back(p);
  int by_sector = 0, completed = 0;
  for (const test::NamedProblem& p : problems) {
    SCOPED_TRACE(p.label);
    const test::BruteForceResult best = test::bruteForce(p.problem);
    const MissionUpperBound flat = certify(p.problem);
    for (int q : {6}) {
      MissionBoundOptions o;
      o.node_limit = 200;  // stopped, the bound holds all the same; most of these complete within it
      o.heading_sectors = q;
      const MissionUpperBound b = missionUpperBound(*p.problem, *makeFlightModel(p.problem), o);
      EXPECT_GE(b.bound, best.best_reward);
      EXPECT_GE(b.root_bound, b.bound);
      if (b.sectors == 0) continue;  // in wind the rung has no sector costs: the heading-free graph
      EXPECT_EQ(b.sectors, q);
      ++by_sector;
      if (b.complete && flat.complete) {
        EXPECT_LE(b.bound, flat.bound + 1e-9);
        ++completed;
      }
    }
  }
  EXPECT_GE(by_sector, 4) << "the missions must exercise the sector graph";
  EXPECT_GE(completed, 4);
  const Scenario s = test::randomOrienteeringScenario(12, 1, 200.0, 3);
  MissionBoundOptions o;
  o.node_limit = 100000;
  o.heading_sectors = 8;
  const auto problem = buildReplanningProblem(s);
  const MissionUpperBound kinematic = missionUpperBound(*problem, *makeFlightModel(problem), o);
  EXPECT_EQ(kinematic.sectors, 0);
  EXPECT_DOUBLE_EQ(kinematic.bound, test::kinematicOptimum(s));
}

}  // namespace pdm
