// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/beam_search_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "planning/brute_force.h"
#include "planning/planner_registry.h"
#include "planning/small_problems.h"
#include "mission/route_evaluator.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

std::shared_ptr<const ReplanningProblem> problemFor(const std::string& name) {
  static std::map<std::string, std::shared_ptr<const ReplanningProblem>> problems;
  auto& p = problems[name];
  if (!p) p = buildReplanningProblem(test::bundledScenario(name));
  return p;
}

// paper-10wp grown to `waypoints` by copies of its waypoints 2..10, turned about home and given other
// rewards: larger problems of the same kind, without depending on generated scenario files.
std::shared_ptr<const ReplanningProblem> grownPaper(int waypoints, int variant) {
  Scenario s = test::bundledScenario("paper-10wp");
  const std::vector<Waypoint> base = s.waypoints;
  for (int id = 11; id <= waypoints; ++id) {
    const Waypoint& src = base[static_cast<std::size_t>((id + variant) % 9 + 1)];
    const double a = 0.9 * id + 0.5 * variant, scale = 0.6 + 0.05 * (id % 5);
    Waypoint w = src;
    w.id = id;
    w.name.clear();
    w.x_m = scale * (std::cos(a) * src.x_m - std::sin(a) * src.y_m);
    w.y_m = scale * (std::sin(a) * src.x_m + std::cos(a) * src.y_m);
    w.reward = 30 + (id * 37 + variant * 11) % 70;
    s.waypoints.push_back(w);
  }
  s.initial_route.clear();
  for (int id = 1; id <= waypoints; ++id) s.initial_route.push_back(id);
  s.initial_route.push_back(1);
  return buildReplanningProblem(s);
}

PlanResult plan(const std::string& planner, const std::shared_ptr<const ReplanningProblem>& problem,
                const StopCondition& stop = {}, ProgressSink* sink = nullptr,
                const std::map<std::string, std::string>& params = {}) {
  const PlannerRegistry reg = makePlannerRegistry();
  PlannerParams p = reg.paramsFor(planner);
  for (const auto& [k, v] : params) EXPECT_NO_THROW(p.set(k, v)) << k;
  return reg.create(planner, p)->solve(problem, stop, sink);
}

// The route flown again by a fresh evaluator: feasible, with the reward the planner reported.
void expectFeasible(const std::shared_ptr<const ReplanningProblem>& problem, const PlanResult& r) {
  ASSERT_TRUE(r.has_solution);
  RouteEvaluator ev(problem);
  const Evaluation e = ev.evaluate(r.best_route);
  EXPECT_TRUE(e.feasible);
  EXPECT_DOUBLE_EQ(e.reward, r.best_reward);
}

class BeamProgressRecorder : public ProgressSink {
 public:
  explicit BeamProgressRecorder(int stop_after = -1, StopCondition stop = {})
      : stop_after_(stop_after), stop_(std::move(stop)) {}
  void report(const ProgressReport& p) override {
    reports.push_back(p);
    if (stop_after_ >= 0 && static_cast<int>(reports.size()) >= stop_after_) stop_.requestStop();
  }
  std::vector<ProgressReport> reports;

 private:
  int stop_after_;
  StopCondition stop_;
};

}  // namespace

TEST(BeamSearchPlanner, ReachesTheSafeBacktrackingOptimumOnThePaperScenarios) {
  for (const char* name : {"paper-07wp", "paper-08wp", "paper-09wp", "paper-10wp"}) {
    const auto problem = problemFor(name);
    const PlanResult exact = plan("bt-safe", problem);
    ASSERT_EQ(exact.status, PlanStatus::Optimal) << name;
    const PlanResult beam = plan("beam", problem);
    EXPECT_DOUBLE_EQ(beam.best_reward, exact.best_reward) << name;
    EXPECT_NE(beam.status, PlanStatus::Stopped) << name;
    EXPECT_EQ(beam.best_route, exact.best_route) << name;  // the same tie-break by margin
    expectFeasible(problem, beam);
    EXPECT_LT(beam.counters.legs, exact.counters.legs) << name;  // the point of a heuristic
  }
}

TEST(BeamSearchPlanner, WithoutBoundsOrLocalSearchStillReachesThePaperOptima) {
  for (const char* name : {"paper-07wp", "paper-09wp"}) {
    const auto problem = problemFor(name);
    const PlanResult exact = plan("bt-safe", problem);
    const PlanResult beam =
        plan("beam", problem, {}, nullptr, {{"bounds", "false"}, {"local_search", "false"}});
    EXPECT_DOUBLE_EQ(beam.best_reward, exact.best_reward) << name;
    expectFeasible(problem, beam);
  }
}

TEST(BeamSearchPlanner, NeverBeatsTheCertifiedOptimumAndOnlyClaimsOptimalityWhenRight) {
  for (int variant : {0, 1, 2}) {
    const auto problem = grownPaper(12, variant);
    const PlanResult exact = plan("bt-safe", problem);
    ASSERT_EQ(exact.status, PlanStatus::Optimal);
    for (const char* width : {"1", "8"}) {
      const PlanResult beam = plan("beam", problem, {}, nullptr, {{"width", width}, {"max_width", width}});
      expectFeasible(problem, beam);
      EXPECT_LE(beam.best_reward, exact.best_reward) << "variant " << variant << " width " << width;
      if (beam.status == PlanStatus::Optimal) {
        EXPECT_DOUBLE_EQ(beam.best_reward, exact.best_reward);
      }
    }
  }
}

TEST(BeamSearchPlanner, MatchesBruteForceOnSmallProblemsAndNeverClaimsAWrongOptimum) {
  for (const test::NamedProblem& np : test::smallProblems()) {
    const test::BruteForceResult truth = test::bruteForce(np.problem);
    for (const auto& params : std::vector<std::map<std::string, std::string>>{
             {}, {{"width", "1"}, {"max_width", "1"}}, {{"bounds", "false"}}}) {
      const PlanResult beam = plan("beam", np.problem, {}, nullptr, params);
      EXPECT_LE(beam.best_reward, truth.best_reward) << np.label;
      if (params.empty() || beam.status == PlanStatus::Optimal) {
        EXPECT_DOUBLE_EQ(beam.best_reward, truth.best_reward) << np.label;  // defaults, or a claim
      }
      if (beam.status == PlanStatus::Optimal) {
        EXPECT_DOUBLE_EQ(beam.best.margin, truth.best_margin) << np.label;  // a claim covers the tie-break
      }
    }
  }
}

TEST(BeamSearchPlanner, CallBudgetIsHonouredWithinOneCall) {
  const auto problem = grownPaper(15, 0);
  const long full = plan("beam", problem).counters.calls;
  for (long budget : {1L, 2L, 5L}) {
    ASSERT_GT(full, budget);
    const PlanResult r = plan("beam", problem, StopCondition::maxCalls(budget));
    EXPECT_EQ(r.status, PlanStatus::Stopped);
    EXPECT_EQ(r.counters.calls, budget);
  }
}

TEST(BeamSearchPlanner, LegBudgetIsHonouredWithinOneEvaluation) {
  const auto problem = grownPaper(15, 1);
  for (long budget : {1L, 20L, 60L}) {
    const PlanResult r = plan("beam", problem, StopCondition::maxLegs(budget));
    EXPECT_EQ(r.status, PlanStatus::Stopped);
    // One evaluation flies at most one leg per waypoint and the return.
    EXPECT_LE(r.counters.legs, budget + static_cast<long>(problem->candidates.size()) + 1);
  }
}

TEST(BeamSearchPlanner, EarlyStopReturnsAFeasibleRoute) {
  const auto problem = grownPaper(15, 2);
  const PlanResult full = plan("beam", problem);
  for (long legs : {5L, full.counters.legs / 4}) {
    const PlanResult early = plan("beam", problem, StopCondition::maxLegs(legs));
    EXPECT_EQ(early.status, PlanStatus::Stopped);
    expectFeasible(problem, early);  // the straight return home is flown first
    EXPECT_LE(early.best_reward, full.best_reward);
    ASSERT_FALSE(early.history.empty());
    EXPECT_DOUBLE_EQ(early.history.back().best_reward, early.best_reward);
  }
}

TEST(BeamSearchPlanner, ReportsProgressAndStopsWhenTheSinkAsks) {
  const auto problem = grownPaper(15, 0);
  BeamProgressRecorder sink;
  const PlanResult r = plan("beam", problem, {}, &sink);
  ASSERT_GE(sink.reports.size(), 1u);
  for (std::size_t i = 1; i < sink.reports.size(); ++i) {
    EXPECT_GE(sink.reports[i].fraction, sink.reports[i - 1].fraction);
    EXPECT_GE(sink.reports[i].calls, sink.reports[i - 1].calls);
  }
  EXPECT_EQ(sink.reports.back().calls, r.counters.calls);  // the final report is complete
  EXPECT_DOUBLE_EQ(sink.reports.back().fraction, 1.0);
  EXPECT_DOUBLE_EQ(sink.reports.back().best_reward, r.best_reward);

  const StopCondition cancel;
  BeamProgressRecorder stopper(1, cancel);  // asks to stop at its first report
  const PlanResult stopped = plan("beam", problem, cancel, &stopper);
  EXPECT_EQ(stopped.status, PlanStatus::Stopped);
  EXPECT_LT(stopped.counters.legs, r.counters.legs);
  expectFeasible(problem, stopped);
}

TEST(BeamSearchPlanner, ExternalStopRequestEndsTheSearchAtOnce) {
  StopCondition stop;
  stop.requestStop();
  const PlanResult r = plan("beam", grownPaper(15, 0), stop);
  EXPECT_EQ(r.status, PlanStatus::Stopped);
  EXPECT_EQ(r.counters.calls, 0);
  EXPECT_FALSE(r.has_solution);
}

TEST(BeamSearchPlanner, IsDeterministic) {
  const auto problem = grownPaper(15, 1);
  const PlanResult a = plan("beam", problem);
  const PlanResult b = plan("beam", problem);
  EXPECT_EQ(a.best_route, b.best_route);
  EXPECT_EQ(a.counters.calls, b.counters.calls);
  EXPECT_EQ(a.counters.legs, b.counters.legs);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(BeamSearchPlanner, WiderPassesNeverEndWorse) {
  const auto problem = grownPaper(15, 2);
  const PlanResult narrow = plan("beam", problem, {}, nullptr, {{"width", "1"}, {"max_width", "1"}});
  const PlanResult wide = plan("beam", problem, {}, nullptr, {{"width", "1"}, {"max_width", "64"}});
  EXPECT_GE(wide.best_reward, narrow.best_reward);  // the first pass of `wide` is `narrow`
}

TEST(BeamSearchPlanner, RegistryDeclaresItsParameters) {
  const PlannerRegistry reg = makePlannerRegistry();
  const PlannerInfo* info = reg.find("beam");
  ASSERT_NE(info, nullptr);
  EXPECT_TRUE(info->anytime);
  EXPECT_TRUE(info->deterministic);
  EXPECT_FALSE(info->exact);
  PlannerParams p = reg.paramsFor("beam");
  EXPECT_EQ(p.getInt("width"), 8);
  EXPECT_TRUE(p.getBool("local_search"));
  EXPECT_GE(p.getInt("max_width"), p.getInt("width"));
  EXPECT_THROW(p.set("width", "0"), ConfigurationError);  // out of range
  EXPECT_THROW(p.set("nosuch", "1"), ConfigurationError);
  EXPECT_NO_THROW(p.set("local_search", "false"));
  const auto options = BeamSearchPlanner::optionsFrom(p);
  EXPECT_FALSE(options.local_search);
  EXPECT_EQ(reg.create("beam", p)->name(), "beam");
}

}  // namespace pdm
