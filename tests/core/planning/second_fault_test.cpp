// SPDX-License-Identifier: GPL-3.0-or-later
// Adding a fault never lowers the energy a route needs nor raises the best reward (docs/simulator.md,
// "Several faults"): random second faults, from the replanning point on (the first fault's onset), on the
// paper scenarios and generated ones, checked route by route, with the exact planner and by brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "brute_force.h"
#include "mission/leg_table.h"
#include "mission/seeded_random.h"
#include "planning/exact_planner.h"
#include "small_problems.h"

namespace pdm {
namespace {

// A second fault: either motor, any efficiency a fault may have, fully developed or partly, from the
// replanning point to 15 minutes after it (sometimes exactly at it).
MotorFault randomSecondFault(SeededRandom& rng, double t_first_s) {
  MotorFault f;
  f.motor = rng.uniform01() < 0.5 ? 1 : 2;
  f.efficiency = rng.uniform(0.05, 0.85);
  f.magnitude = rng.uniform01() < 0.5 ? 1.0 : rng.uniform(0.2, 1.0);
  f.onset.kind = FaultOnset::Kind::Time;
  f.onset.time_s = rng.uniform01() < 0.2 ? t_first_s : t_first_s + rng.uniform(0.0, 900.0);
  return f;
}

struct Variant {
  std::string label;
  std::shared_ptr<const ReplanningProblem> base, more;
};

// `count` copies of the scenario, each with one random second fault.
std::vector<Variant> withSecondFaults(const std::string& label, const Scenario& sc, int count,
                                      std::uint64_t seed) {
  std::vector<Variant> out;
  const auto base = buildReplanningProblem(sc);
  EXPECT_TRUE(base->fault_occurred) << label;
  SeededRandom rng(seed);
  for (int k = 0; k < count; ++k) {
    Scenario s = sc;
    const MotorFault f = randomSecondFault(rng, base->fault_time_s);
    s.faults.push_back(f);
    out.push_back({label + ", second fault motor " + std::to_string(f.motor) + " eff " +
                       std::to_string(f.efficiency) + " mag " + std::to_string(f.magnitude) + " at " +
                       std::to_string(f.onset.time_s) + " s",
                   base, buildReplanningProblem(s)});
  }
  return out;
}

std::vector<Variant> variants() {
  std::vector<Variant> all;
  auto add = [&](const std::vector<Variant>& v) { all.insert(all.end(), v.begin(), v.end()); };
  add(withSecondFaults("paper-07wp", test::bundledScenario("paper-07wp"), 10, 1));
  add(withSecondFaults("paper-08wp", test::bundledScenario("paper-08wp"), 10, 2));
  add(withSecondFaults("paper-10wp", test::bundledScenario("paper-10wp"), 6, 3));
  add(withSecondFaults("random 7 wp seed 2", test::randomScenario(7, 2), 10, 4));
  add(withSecondFaults("random 8 wp seed 5", test::randomScenario(8, 5), 8, 5));
  return all;
}

// Routes to fly: every single waypoint and pair, then home (every way the energy can be spent).
std::vector<std::vector<int>> shortRoutes(const ReplanningProblem& p) {
  std::vector<std::vector<int>> out;
  for (int a : p.candidates) {
    out.push_back({a, p.home_id});
    for (int b : p.candidates)
      if (b != a) out.push_back({a, b, p.home_id});
  }
  return out;
}

}  // namespace

TEST(SecondFault, KeepsTheReplanningPointAndNeverLowersTheEnergyARouteNeeds) {
  int compared = 0, lost = 0;
  for (const Variant& v : variants()) {
    SCOPED_TRACE(v.label);
    ASSERT_EQ(v.more->start.t_s, v.base->start.t_s) << "replanning starts at the first onset";
    ASSERT_EQ(v.more->start.battery.q_b, v.base->start.battery.q_b);
    RouteEvaluator base(v.base), more(v.more);
    for (const std::vector<int>& route : shortRoutes(*v.base)) {
      const Evaluation a = base.evaluate(route), b = more.evaluate(route);
      if (b.feasible) {
        ASSERT_TRUE(a.feasible) << "a route the second fault flies home must fly home without it";
      }
      if (!a.feasible) continue;
      if (!b.feasible) {
        ++lost;
        continue;
      }
      ++compared;
      const double ea = energyUsedWh(*v.base->model, v.base->start, *a.end);
      const double eb = energyUsedWh(*v.more->model, v.more->start, *b.end);
      // Equal drives integrate bit for bit; a worse drive costs far more than the integrator's tolerance.
      EXPECT_GE(eb, ea) << "route of " << route.size() << " legs starting " << route.front();
      EXPECT_LE(b.reward, a.reward);
    }
  }
  EXPECT_GT(compared, 100) << "enough routes fly home under both";
  EXPECT_GT(lost, 10) << "and some second faults do cost routes";
}

TEST(SecondFault, NeverRaisesTheBestReward) {
  int worse = 0;
  for (const Variant& v : variants()) {
    SCOPED_TRACE(v.label);
    const PlanResult a = ExactPlanner().solve(v.base, {}, nullptr);
    const PlanResult b = ExactPlanner().solve(v.more, {}, nullptr);
    ASSERT_NE(a.status, PlanStatus::Stopped);
    ASSERT_NE(b.status, PlanStatus::Stopped);
    if (!a.has_solution) {
      EXPECT_FALSE(b.has_solution) << "no route without the second fault, none with it";
      continue;
    }
    if (!b.has_solution) {
      ++worse;
      continue;
    }
    EXPECT_LE(b.best_reward, a.best_reward);
    if (b.best_reward < a.best_reward) ++worse;
  }
  EXPECT_GT(worse, 5) << "the sample holds second faults that matter";
}

TEST(SecondFault, ExactEqualsBruteForceAndNeitherGainsOnSevenWaypoints) {
  for (const Variant& v : withSecondFaults("random 7 wp seed 2", test::randomScenario(7, 2), 6, 11)) {
    SCOPED_TRACE(v.label);
    const test::BruteForceResult without = test::bruteForce(v.base);
    const test::BruteForceResult with = test::bruteForce(v.more);
    EXPECT_LE(with.best_reward, without.best_reward);
    const PlanResult exact = ExactPlanner().solve(v.more, {}, nullptr);
    ASSERT_EQ(exact.has_solution, std::isfinite(with.best_reward));
    if (exact.has_solution) {
      EXPECT_DOUBLE_EQ(exact.best_reward, with.best_reward);
      EXPECT_EQ(exact.best_route, with.widest_route);
    }
  }
}

}  // namespace pdm
