// SPDX-License-Identifier: GPL-3.0-or-later
// One token stops a predictor and a planner (parallel/work_control.h, planning/stop_condition.h): a Cancel
// held by the caller ends a Monte-Carlo run, an unscented run and a planner's search alike. The stop comes
// from the work's own progress (after a number of samples), never from a clock.
#include <gtest/gtest.h>

#include "loop/campaign.h"
#include "mission/replanning_problem.h"
#include "parallel/work_control.h"
#include "planning/plan_termination.h"
#include "planning/planner_registry.h"
#include "planning/stop_condition.h"
#include "support/test_scenarios.h"
#include "uncertainty/monte_carlo_predictor.h"
#include "uncertainty/unscented_predictor.h"

namespace pdm {
namespace {

const std::vector<int> kCancelRoute{4, 8, 9, 7, 1};

TEST(SharedCancel, APredictorAndAPlannerStopOnTheSameToken) {
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  const auto problem = buildReplanningProblem(s);
  const WorkControl cancel;
  const StopCondition stop = StopCondition(cancel) | StopCondition::maxCalls(1000000);
  EXPECT_TRUE(stop.control().sharesTokenWith(cancel));

  // Monte Carlo on one thread: the third sample's report asks to stop, so exactly three are flown.
  MonteCarloOptions mc;
  mc.samples = 20;
  mc.threads = 1;
  mc.control = stop.control().withProgress([&](long done, long, std::string_view) {
    if (done == 3) cancel.requestStop();
  });
  const MonteCarloResult partial = predictMonteCarlo(problem, *s.uncertainty, kCancelRoute, mc);
  EXPECT_TRUE(partial.cancelled);
  EXPECT_EQ(partial.outcomes.size(), 3u);

  // The same token, now stopped, ends the unscented transform and the planner before they do any work.
  UnscentedOptions ut;
  ut.control = cancel;
  EXPECT_TRUE(predictUnscented(problem, *s.uncertainty, kCancelRoute, ut).cancelled);
  const PlannerRegistry registry = makePlannerRegistry();
  const PlanResult r = registry.create("bt", registry.paramsFor("bt"))->solve(problem, stop, nullptr);
  EXPECT_EQ(r.status, PlanStatus::Stopped);
  EXPECT_LE(r.counters.calls, 1);  // at most the call in progress
  EXPECT_EQ(planTermination(r, stop, true), PlanTermination::Cancelled);
}

TEST(SharedCancel, AnUnstoppedTokenChangesNothing) {
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  const auto problem = buildReplanningProblem(s);
  MonteCarloOptions mc;
  mc.samples = 8;
  mc.threads = 2;
  long last = 0;
  mc.control = WorkControl([&](long done, long total, std::string_view) {
    EXPECT_EQ(total, 8);
    EXPECT_EQ(done, last + 1);  // serialised, in order
    last = done;
  });
  const MonteCarloResult with = predictMonteCarlo(problem, *s.uncertainty, kCancelRoute, mc);
  mc.control = {};
  const MonteCarloResult without = predictMonteCarlo(problem, *s.uncertainty, kCancelRoute, mc);
  EXPECT_EQ(last, 8);
  EXPECT_FALSE(with.cancelled);
  EXPECT_EQ(with.summary.reward.mean, without.summary.reward.mean);
  EXPECT_EQ(with.summary.failures, without.summary.failures);
}

TEST(SharedCancel, ACampaignStopsStartingFlightsAndReturnsTheOnesFlown) {
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  CampaignOptions o;
  o.runs = 3;
  o.threads = 1;
  const WorkControl stopped;
  stopped.requestStop();
  EXPECT_TRUE(flyCampaign(s, o, stopped).empty());
  std::vector<long> reports;
  const WorkControl control([&](long done, long total, std::string_view) {
    EXPECT_EQ(total, 3);
    reports.push_back(done);
  });
  const WorkControl after_first = control.withProgress([&](long done, long total, std::string_view text) {
    control.report(done, total, text);
    control.requestStop();  // after the first flight
  });
  const std::vector<CampaignRun> runs = flyCampaign(s, o, after_first);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].seed, o.seed);
  EXPECT_EQ(reports, std::vector<long>{1});
}

TEST(SharedCancel, PredictionMethodsKeepTheirNames) {
  EXPECT_EQ(predictionMethodName(PredictionMethod::MonteCarlo), "mc");
  EXPECT_EQ(predictionMethodName(PredictionMethod::Unscented), "ut");
  EXPECT_EQ(PredictionSummary{}.method, PredictionMethod::MonteCarlo);
}

}  // namespace
}  // namespace pdm
