// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/scenario_generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "io/scenario_io.h"
#include "mission/replanning_problem.h"
#include "mission/seeded_random.h"

namespace pdm {
namespace {

Scenario generate(int waypoints, std::uint64_t seed) {
  GeneratorOptions o;
  o.waypoints = waypoints;
  o.seed = seed;
  return generateScenario(o);
}

}  // namespace

TEST(ScenarioGenerator, SameSeedGivesTheSameScenarioAndAnotherSeedAnother) {
  EXPECT_EQ(generate(15, 7), generate(15, 7));
  EXPECT_EQ(writeScenarioText(generate(15, 7)), writeScenarioText(generate(15, 7)));
  EXPECT_NE(generate(15, 7).waypoints, generate(15, 8).waypoints);
  // A longer scenario starts like a shorter one of the same seed: waypoint k does not depend on N.
  const Scenario a = generate(10, 3), b = generate(20, 3);
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) EXPECT_EQ(a.waypoints[i], b.waypoints[i]) << i;
}

TEST(ScenarioGenerator, KnownDrawsOfTheOwnGeneratorNeverChange) {
  // SplitMix64 reference values (seed 0): the scenarios bundled in scenarios/random-* depend on them.
  SeededRandom rng(0);
  EXPECT_EQ(rng.next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(rng.next(), 0x6E789E6AA1B965F4ull);
  SeededRandom ints(42);
  for (int i = 0; i < 1000; ++i) {
    const long v = ints.uniformInt(30, 100);
    EXPECT_GE(v, 30);
    EXPECT_LE(v, 100);
  }
}

TEST(ScenarioGenerator, WrittenScenarioParsesBackValidAndEqual) {
  for (std::uint64_t seed : {1ull, 2ull, 99ull}) {
    const Scenario s = generate(25, seed);
    const ScenarioLoadResult r = parseScenarioText(writeScenarioText(s), ".");
    ASSERT_TRUE(r.ok()) << (r.issues.empty() ? "" : r.issues.front().toString());
    EXPECT_EQ(*r.scenario, s);
  }
}

TEST(ScenarioGenerator, RespectsTheRangesAndThePaperSetup) {
  const GeneratorOptions o;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Scenario s = generate(60, seed);
    ASSERT_EQ(s.waypoints.size(), 60u);
    EXPECT_EQ(s.vehicle_ref, "edge540");
    std::set<int> ids;
    for (const Waypoint& w : s.waypoints) {
      ids.insert(w.id);
      EXPECT_GE(w.airspeed_mps, 25.0);
      EXPECT_LE(w.airspeed_mps, 45.0);
      EXPECT_EQ(w.airspeed_mps, std::round(w.airspeed_mps));
      EXPECT_GE(w.bank_deg, 10.0);
      EXPECT_LE(w.bank_deg, 30.0);
      EXPECT_GE(w.reward, 30.0);
      EXPECT_LE(w.reward, 100.0);
      EXPECT_EQ(w.reward, std::round(w.reward));
      if (w.id == 1) {
        EXPECT_EQ(w.x_m, 0.0);
        EXPECT_EQ(w.y_m, 0.0);
        EXPECT_EQ(w.z_m, 0.0);
        continue;
      }
      EXPECT_LE(std::abs(w.x_m), o.half_extent_m);
      EXPECT_LE(std::abs(w.y_m), o.half_extent_m);
      EXPECT_GE(w.z_m, 300.0);
      EXPECT_LE(w.z_m, 900.0);
    }
    EXPECT_EQ(ids.size(), 60u);
    EXPECT_EQ(*ids.begin(), 1);
    EXPECT_EQ(*ids.rbegin(), 60);
    // Apart as asked: 60 waypoints fit a 12 km box at 500 m with room to spare.
    for (std::size_t i = 0; i < s.waypoints.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_GE(
            std::hypot(s.waypoints[i].x_m - s.waypoints[j].x_m, s.waypoints[i].y_m - s.waypoints[j].y_m),
            o.min_separation_m);
    ASSERT_EQ(s.initial_route.size(), 61u);
    for (int k = 0; k < 60; ++k) EXPECT_EQ(s.initial_route[static_cast<std::size_t>(k)], k + 1);
    EXPECT_EQ(s.initial_route.back(), 1);
    ASSERT_EQ(s.faults.size(), 1u);
    EXPECT_EQ(s.faults[0].motor, 2);
    EXPECT_EQ(s.faults[0].efficiency, 0.4);
    EXPECT_EQ(s.faults[0].onset.kind, FaultOnset::Kind::Leg);
    EXPECT_EQ(s.faults[0].onset.leg_from, 2);
    EXPECT_EQ(s.faults[0].onset.leg_to, 3);
    EXPECT_EQ(s.faults[0].onset.fraction, 0.5);
  }
}

TEST(ScenarioGenerator, TheFaultHappensOnTheLegFromTwoToThree) {
  const auto problem = buildReplanningProblem(generate(8, 4));
  EXPECT_TRUE(problem->fault_occurred);
  EXPECT_EQ(problem->start.visited, (std::vector<int>{1, 2}));
  EXPECT_EQ(problem->candidates.size(), 6u);
}

TEST(ScenarioGenerator, RejectsAWaypointCountOutsideTwoToTwoHundred) {
  EXPECT_THROW((void)generate(1, 1), std::invalid_argument);
  EXPECT_THROW((void)generate(201, 1), std::invalid_argument);
  EXPECT_NO_THROW((void)generate(200, 1));
  const Scenario two = generate(2, 1);
  EXPECT_EQ(two.initial_route, (std::vector<int>{1, 2, 1}));
  EXPECT_EQ(two.faults[0].onset.leg_to, 1);  // no waypoint 3: the fault comes on the way home
  EXPECT_TRUE(parseScenarioText(writeScenarioText(two), ".").ok());
}

TEST(ScenarioGenerator, HealthyHasNoFaultTheSameWaypointsAndIsPlannedFromTakeOff) {
  GeneratorOptions o;
  o.waypoints = 12;
  o.seed = 4;
  const Scenario faulted = generateScenario(o);
  o.healthy = true;
  const Scenario healthy = generateScenario(o);
  EXPECT_TRUE(healthy.faults.empty());
  EXPECT_EQ(healthy.waypoints, faulted.waypoints);
  EXPECT_EQ(healthy.initial_route, faulted.initial_route);
  EXPECT_NE(healthy.name.find("--healthy"), std::string::npos) << healthy.name;
  const auto problem = buildReplanningProblem(healthy);
  EXPECT_FALSE(problem->fault_occurred);
  EXPECT_EQ(problem->start.visited, (std::vector<int>{1}));
  EXPECT_EQ(problem->candidates.size(), 11u);  // every waypoint but home
  const ScenarioLoadResult r = parseScenarioText(writeScenarioText(healthy), ".");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r.scenario, healthy);
}

TEST(ScenarioGenerator, AWiderBoxSpreadsTheWaypointsAndIsNamedInTheCommand) {
  GeneratorOptions o;
  o.waypoints = 40;
  o.seed = 2;
  o.half_extent_m = 10000.0;
  const Scenario wide = generateScenario(o);
  double farthest = 0.0;
  for (const Waypoint& w : wide.waypoints) {
    EXPECT_LE(std::max(std::abs(w.x_m), std::abs(w.y_m)), 10000.0);
    farthest = std::max(farthest, std::max(std::abs(w.x_m), std::abs(w.y_m)));
  }
  EXPECT_GT(farthest, 6000.0);  // 40 uniform draws in [-10, 10] km all inside 6 km: (0.6^2)^39, never
  EXPECT_NE(wide.name.find("--extent 10000"), std::string::npos) << wide.name;
  EXPECT_EQ(generate(40, 2).name.find("--extent"), std::string::npos);
}

}  // namespace pdm
