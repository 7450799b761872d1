// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/particle_filter_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "planning/backtracking_planner.h"
#include "planning/planner_registry.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

std::shared_ptr<const ReplanningProblem> pfProblem(const char* name) {
  static std::map<std::string, std::shared_ptr<const ReplanningProblem>> problems;
  auto& p = problems[name];
  if (!p) p = buildReplanningProblem(test::bundledScenario(name));
  return p;
}

PlanResult runPf(const char* scenario, ParticleFilterPlanner::Options o, const StopCondition& stop = {},
                 ProgressSink* sink = nullptr) {
  ParticleFilterPlanner pf(std::move(o));
  return pf.solve(pfProblem(scenario), stop, sink);
}

ParticleFilterPlanner::Options withSeed(std::uint64_t seed, int particles = 10, int threads = 1) {
  ParticleFilterPlanner::Options o;
  o.seed = seed;
  o.particles = particles;
  o.threads = threads;
  return o;
}

class PfProgressRecorder : public ProgressSink {
 public:
  void report(const ProgressReport& p) override { reports.push_back(p); }
  std::vector<ProgressReport> reports;
};

}  // namespace

TEST(ParticleFilterPlanner, SameSeedGivesTheSameResultWhateverTheThreadCount) {
  for (std::uint64_t seed : {3u, 11u}) {
    const PlanResult one = runPf("paper-08wp", withSeed(seed, 10, 1));
    const PlanResult two = runPf("paper-08wp", withSeed(seed, 10, 2));
    const PlanResult again = runPf("paper-08wp", withSeed(seed, 10, 1));
    ASSERT_TRUE(one.has_solution);
    EXPECT_EQ(one.best_route, two.best_route);
    EXPECT_EQ(one.best_reward, two.best_reward);
    EXPECT_EQ(one.counters.calls, two.counters.calls);
    EXPECT_EQ(one.counters.calls_unique, two.counters.calls_unique);
    EXPECT_EQ(one.iterations, two.iterations);
    ASSERT_EQ(one.candidates.size(), two.candidates.size());
    for (std::size_t i = 0; i < one.candidates.size(); ++i)
      EXPECT_EQ(one.candidates[i].route, two.candidates[i].route);
    EXPECT_EQ(one.best_route, again.best_route);
    EXPECT_EQ(one.counters.calls, again.counters.calls);
    EXPECT_EQ(one.counters.legs, again.counters.legs);
  }
}

TEST(ParticleFilterPlanner, DifferentSeedsExploreDifferently) {
  const PlanResult first = runPf("paper-08wp", withSeed(1));
  bool differs = false;
  for (std::uint64_t seed = 2; seed <= 6 && !differs; ++seed) {
    const PlanResult r = runPf("paper-08wp", withSeed(seed));
    differs = r.counters.calls != first.counters.calls || r.best_route != first.best_route ||
              r.counters.calls_unique != first.counters.calls_unique;
  }
  EXPECT_TRUE(differs);
}

TEST(ParticleFilterPlanner, DefaultsFollowThePaperInDeterministicMode) {
  const PlanResult r = runPf("paper-07wp", withSeed(1));
  ASSERT_TRUE(r.has_solution);
  EXPECT_EQ(r.status, PlanStatus::Feasible);  // never 'optimal': a sampler proves nothing
  EXPECT_EQ(r.iterations, static_cast<long>(pfProblem("paper-07wp")->candidates.size()));  // D = N
  EXPECT_EQ(r.best_route.back(), 1);
  EXPECT_LT(r.counters.calls_unique, r.counters.calls);  // resampled particles repeat test paths
  EXPECT_GE(r.counters.legs_uncached, r.counters.legs);
}

// Seeded statistics against the certified optimum: with K = 10, 30 seeds, PF reaches at least Table 3's
// fraction of the optimum on each paper scenario (230.2 / 236, 285.5 / 298, 368.6 / 383, 382.9 / 413) with
// no more calls on average than Table 3's, and the runs spread (a sampler, not a fixed route).
TEST(ParticleFilterPlanner, MeetsTableThreeFractionOfTheOptimumWithNoMoreCalls) {
  struct TableThree {
    const char* scenario;
    double fraction, calls;
  };
  for (const TableThree& row :
       {TableThree{"paper-07wp", 230.2 / 236, 145.6}, TableThree{"paper-08wp", 285.5 / 298, 199.2},
        TableThree{"paper-09wp", 368.6 / 383, 292.0}, TableThree{"paper-10wp", 382.9 / 413, 331.2}}) {
    const char* scenario = row.scenario;
    BacktrackingPlanner bt(BacktrackingPlanner::Pruning::OnPrefixFailure);
    const PlanResult best = bt.solve(pfProblem(scenario), {}, nullptr);
    ASSERT_TRUE(best.has_solution);
    const int runs = 30;
    double sum = 0.0, sum2 = 0.0, calls = 0.0;
    int optimal = 0;
    for (int seed = 1; seed <= runs; ++seed) {
      const PlanResult r = runPf(scenario, withSeed(static_cast<std::uint64_t>(seed)));
      ASSERT_TRUE(r.has_solution) << scenario << " seed " << seed;
      EXPECT_LE(r.best_reward, best.best_reward + 1e-9);
      sum += r.best_reward;
      sum2 += r.best_reward * r.best_reward;
      calls += static_cast<double>(r.counters.calls);
      optimal += r.best_reward >= best.best_reward - 1e-9 ? 1 : 0;
    }
    const double mean = sum / runs;
    const double sd = std::sqrt(std::max(0.0, sum2 / runs - mean * mean));
    std::printf(
        "[   pf   ] %s K=10: reward %.1f (%.1f) of optimum %.0f = %.1f %% (paper %.1f %%), %d/%d optimal, "
        "mean calls %.1f (paper %.1f)\n",
        scenario, mean, sd, best.best_reward, 100 * mean / best.best_reward, 100 * row.fraction, optimal,
        runs, calls / runs, row.calls);
    EXPECT_GE(mean / best.best_reward, row.fraction) << scenario;
    EXPECT_LE(calls / runs, row.calls) << scenario;
    EXPECT_TRUE(sd > 0.0 || optimal == runs) << scenario;
  }
}

TEST(ParticleFilterPlanner, HonoursACallBudgetWithinOneCall) {
  for (int threads : {1, 2}) {
    for (long limit : {1L, 17L, 40L}) {
      const PlanResult r = runPf("paper-08wp", withSeed(5, 10, threads), StopCondition::maxCalls(limit));
      EXPECT_EQ(r.status, PlanStatus::Stopped);
      EXPECT_LE(r.counters.calls, limit) << threads << " threads";
      EXPECT_GE(r.counters.calls, limit) << threads << " threads";
    }
  }
}

TEST(ParticleFilterPlanner, StoppedEarlyReturnsAFeasibleRouteFoundSoFar) {
  const PlanResult r = runPf("paper-08wp", withSeed(2), StopCondition::maxCalls(25));
  EXPECT_EQ(r.status, PlanStatus::Stopped);
  ASSERT_TRUE(r.has_solution);
  RouteEvaluator check(pfProblem("paper-08wp"));
  const Evaluation e = check.evaluate(r.best_route);
  EXPECT_TRUE(e.feasible);
  EXPECT_DOUBLE_EQ(e.reward, r.best_reward);
}

TEST(ParticleFilterPlanner, StopsWhenAStopIsRequestedDuringAReport) {
  const StopCondition stop;
  class StopAtFirst : public ProgressSink {
   public:
    explicit StopAtFirst(StopCondition s) : stop(std::move(s)) {}
    void report(const ProgressReport&) override {
      if (++seen == 1) stop.requestStop();  // at the first report; a copy shares the planner's token
    }
    StopCondition stop;
    int seen = 0;
  } sink(stop);
  const PlanResult r = runPf("paper-08wp", withSeed(4), stop, &sink);
  EXPECT_EQ(r.status, PlanStatus::Stopped);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_TRUE(r.has_solution);
}

TEST(ParticleFilterPlanner, ReportsProgressEveryIteration) {
  PfProgressRecorder sink;
  const PlanResult r = runPf("paper-08wp", withSeed(9), {}, &sink);
  const long depth = static_cast<long>(pfProblem("paper-08wp")->candidates.size());
  ASSERT_EQ(r.iterations, depth);
  std::set<long> iterations;
  double fraction = 0.0;
  for (const ProgressReport& p : sink.reports) {
    iterations.insert(p.iteration);
    EXPECT_GE(p.fraction, fraction);
    fraction = p.fraction;
  }
  for (long d = 1; d <= depth; ++d) EXPECT_EQ(iterations.count(d), 1u) << "iteration " << d;
  EXPECT_DOUBLE_EQ(fraction, 1.0);
}

TEST(ParticleFilterPlanner, LiteralSwitchesStillReturnFeasibleRoutes) {
  ParticleFilterPlanner::Options o = withSeed(6);
  o.weight = ParticleFilterPlanner::Weight::Literal;
  o.extend = ParticleFilterPlanner::Extend::Always;
  o.result = ParticleFilterPlanner::Result::Literal;
  o.resample = ParticleFilterPlanner::Resample::Multinomial;
  const PlanResult r = runPf("paper-07wp", o);
  ASSERT_TRUE(r.has_solution);
  RouteEvaluator check(pfProblem("paper-07wp"));
  EXPECT_TRUE(check.evaluate(r.best_route).feasible);
  // The literal result is the last recorded highest-weight prefix, not the best of every test path.
  EXPECT_EQ(r.candidates.size(), 1u);
}

TEST(ParticleFilterPlanner, WithoutTheMemoSameRouteAndCallsButMoreLegs) {
  ParticleFilterPlanner::Options o = withSeed(8);
  const PlanResult memo = runPf("paper-07wp", o);
  o.memoize = false;
  const PlanResult plain = runPf("paper-07wp", o);
  EXPECT_EQ(memo.best_route, plain.best_route);
  EXPECT_EQ(memo.counters.calls, plain.counters.calls);
  EXPECT_EQ(memo.counters.calls_unique, plain.counters.calls_unique);
  EXPECT_GT(plain.counters.legs, memo.counters.legs);
}

TEST(ParticleFilterPlanner, IsRegisteredWithItsParameters) {
  const PlannerRegistry registry = makePlannerRegistry();
  const PlannerInfo* info = registry.find("pf");
  ASSERT_NE(info, nullptr);
  PlannerParams params = registry.paramsFor("pf");
  EXPECT_EQ(params.getInt("particles"), 10);
  EXPECT_EQ(params.getInt("iterations"), 0);
  EXPECT_EQ(params.getChoice("weight"), "last-feasible");
  EXPECT_EQ(params.getChoice("extend_rule"), "unless-short-fails");
  EXPECT_EQ(params.getChoice("result"), "best-seen");
  EXPECT_EQ(params.getChoice("resample"), "systematic");
  EXPECT_TRUE(params.getBool("memoize"));
  EXPECT_NO_THROW(params.set("particles", "20"));
  EXPECT_NO_THROW(params.set("theta_health", "2.5"));
  const ParticleFilterPlanner::Options o = ParticleFilterPlanner::optionsFrom(params);
  EXPECT_EQ(o.particles, 20);
  EXPECT_FALSE(o.theta_reward.has_value());  // unset: taken from the scenario's objective
  EXPECT_EQ(o.theta_health, 2.5);
  EXPECT_EQ(registry.create("pf", params)->name(), "pf");
}

TEST(ParticleFilterPlanner, RejectsBadParametersNamingThem) {
  PlannerParams params = makePlannerRegistry().paramsFor("pf");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"particles", "0"},  {"particles", "2.5"},   {"iterations", "-1"}, {"threads", "65"},
      {"resample", "foo"}, {"weight", "heaviest"}, {"memoize", "yes"},   {"seed", "-3"}};
  for (const auto& [name, value] : bad) {
    try {
      params.set(name, value);
      ADD_FAILURE() << name << "=" << value << " was accepted";
    } catch (const ConfigurationError& e) {
      EXPECT_EQ(e.where(), name);
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(params.getInt("particles"), 10);  // a rejected value leaves the default
}

}  // namespace pdm
