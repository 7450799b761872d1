// SPDX-License-Identifier: GPL-3.0-or-later
// pdm::api::plan: the pipeline of `pdm plan` (same JSON), what stopped a search, the ranking, and the errors.
#include <gtest/gtest.h>

#include <atomic>

#include "api_test_support.h"

namespace pdm::api {
namespace {

using test::pdmJson;
using test::scenario;
using test::scenarioPath;
using test::withoutWallTime;

nlohmann::json reportJson(const PlanReport& r) {
  return withoutWallTime(nlohmann::json::parse(toJson(r)));
}

TEST(ApiPlan, DefaultPlannerGivesTheJsonOfPdmPlan) {
  PlanRequest request;
  request.scenario = scenario("paper-10wp.json");
  const PlanReport r = plan(request);
  EXPECT_EQ(r.planner, defaultPlanner());
  EXPECT_EQ(reportJson(r), withoutWallTime(pdmJson("plan " + scenarioPath("paper-10wp.json") + " --json")));
}

TEST(ApiPlan, ParametersAndSeedAsOnTheCommandLine) {
  PlanRequest request;
  request.scenario = scenario("paper-09wp.json");
  request.planner = "pf";
  request.params = {{"particles", "6"}, {"iterations", "3"}};
  request.seed = 3;
  EXPECT_EQ(reportJson(plan(request)),
            withoutWallTime(pdmJson("plan " + scenarioPath("paper-09wp.json") +
                                    " --planner pf --particles 6 --iterations 3 --seed 3 --json")));
}

TEST(ApiPlan, RiskAwareWithEvaluationGivesTheJsonOfPdmPlan) {
  PlanRequest request;
  request.scenario = scenario("paper-10wp-uncertain.json");
  request.planner = "beam";
  request.risk = 0.1;
  request.samples = 10;
  request.eval_samples = 20;
  request.threads = 2;
  const PlanReport r = plan(request);
  ASSERT_TRUE(r.risk.has_value());
  EXPECT_EQ(r.risk->allowed, 1);  // floor(0.1 * 10)
  ASSERT_TRUE(r.eval.has_value());
  EXPECT_EQ(r.eval->samples, 20);
  EXPECT_EQ(reportJson(r),
            withoutWallTime(pdmJson("plan " + scenarioPath("paper-10wp-uncertain.json") +
                                    " --planner beam --risk 0.1 --samples 10 --eval-samples 20 "
                                    "--threads 2 --json")));
}

TEST(ApiPlan, ResultsDoNotDependOnTheThreadCount) {
  PlanRequest request;
  request.scenario = scenario("paper-10wp-uncertain.json");
  request.planner = "beam";
  request.risk = 0.1;
  request.samples = 10;
  request.threads = 1;
  const nlohmann::json one = reportJson(plan(request));
  request.threads = 2;
  EXPECT_EQ(reportJson(plan(request)), one);
}

TEST(ApiPlan, TheChosenRouteLeadsTheRankedCandidates) {
  PlanRequest request;
  request.scenario = scenario("paper-10wp.json");
  request.planner = "beam";
  const PlanReport r = plan(request);
  ASSERT_TRUE(r.has_solution);
  ASSERT_FALSE(r.candidates.empty());
  EXPECT_EQ(r.candidates.front().route, r.route);
  ASSERT_TRUE(r.best.has_value());
  EXPECT_EQ(r.best->reward, r.reward);
  for (const Candidate& c : r.candidates) {
    EXPECT_TRUE(c.feasible);
    EXPECT_EQ(c.route.back(), 1);
    EXPECT_LE(c.reward, r.reward);
  }
}

TEST(ApiPlan, AFinishedSearchSaysOptimalOrExhausted) {
  PlanRequest request;
  request.scenario = scenario("paper-10wp.json");
  const PlanReport exact = plan(request);
  EXPECT_EQ(exact.status, PlanStatus::Optimal);
  EXPECT_EQ(exact.termination, Termination::Optimal);
  EXPECT_EQ(exact.summary().rfind("exact: optimal, route ", 0), 0u) << exact.summary();
  request.planner = "bt";
  const PlanReport bt = plan(request);
  EXPECT_EQ(bt.status, PlanStatus::Feasible);
  EXPECT_EQ(bt.termination, Termination::Exhausted);
}

// A search stopped by each of its stop conditions says which one did.
TEST(ApiPlan, AStoppedSearchSaysWhatStoppedIt) {
  PlanRequest request;
  request.scenario = scenario("random-15wp-s1.json");
  request.planner = "exact";
  auto stopped = [&](Termination t, const char* words) {
    const PlanReport r = plan(request);
    EXPECT_EQ(r.status, PlanStatus::Stopped) << terminationName(t);
    EXPECT_EQ(r.termination, t) << terminationName(r.termination);
    EXPECT_NE(r.summary().find(words), std::string::npos) << r.summary();
    EXPECT_EQ(nlohmann::json::parse(toJson(r))["termination"], terminationName(t));
  };
  request.max_calls = 3;
  stopped(Termination::CallLimit, "stopped by the call budget");
  request.max_calls.reset();
  request.max_legs = 3;
  stopped(Termination::LegLimit, "stopped by the leg budget");
  request.max_legs.reset();
  request.time_limit_s = 1e-9;  // over before the first check, on any machine
  stopped(Termination::TimeLimit, "stopped by the time limit");
  request.time_limit_s.reset();
  std::stop_source source;
  source.request_stop();
  request.stop = source.get_token();
  stopped(Termination::Cancelled, "stopped by a cancel");
}

TEST(ApiPlan, AProgressCallbackThatSaysStopCancels) {
  PlanRequest request;
  request.scenario = scenario("random-15wp-s1.json");
  request.planner = "exact";
  request.max_calls = 200000;  // far beyond what one progress report takes
  std::atomic<int> reports{0};
  request.progress = [&](const PlanProgress& p) {
    EXPECT_GE(p.calls, 0);
    ++reports;
    return false;
  };
  const PlanReport r = plan(request);
  EXPECT_GE(reports.load(), 1);
  EXPECT_EQ(r.termination, Termination::Cancelled);
  EXPECT_LT(r.calls, 200000);
}

TEST(ApiPlan, BadRequestsNameTheField) {
  auto where = [](const PlanRequest& request) {
    try {
      (void)plan(request);
    } catch (const ConfigurationError& e) {
      return e.where();
    }
    return std::string("(accepted)");
  };
  PlanRequest request;
  EXPECT_EQ(where(request), "scenario");
  request.scenario = scenario("paper-07wp.json");
  request.planner = "nosuch";
  EXPECT_EQ(where(request), "planner");
  request.planner = "pf";
  request.params = {{"particles", "0"}};
  EXPECT_EQ(where(request), "particles");
  request.params = {{"depth", "3"}};
  EXPECT_EQ(where(request), "depth");
  request.params.clear();
  request.max_calls = 0;
  EXPECT_EQ(where(request), "max_calls");
  request.max_calls.reset();
  request.samples = 10;  // only risk-aware
  EXPECT_EQ(where(request), "samples");
  request.samples.reset();
  request.risk = 1.5;
  EXPECT_EQ(where(request), "risk");
}

TEST(ApiPlanners, AreTheRegistrysWithTheirParameters) {
  const std::vector<PlannerDescription> all = planners();
  std::vector<std::string> names;
  for (const PlannerDescription& p : all) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"bt", "bt-safe", "pf", "exact", "beam", "alns"}));
  const auto pf =
      std::find_if(all.begin(), all.end(), [](const PlannerDescription& p) { return p.name == "pf"; });
  ASSERT_NE(pf, all.end());
  const auto particles = std::find_if(pf->parameters.begin(), pf->parameters.end(),
                                      [](const ParameterDescription& p) { return p.name == "particles"; });
  ASSERT_NE(particles, pf->parameters.end());
  EXPECT_EQ(particles->type, ParameterDescription::Type::Int);
  EXPECT_EQ(particles->default_value, "10");
  EXPECT_TRUE(std::any_of(all.begin(), all.end(), [](const PlannerDescription& p) { return p.exact; }));
}

}  // namespace
}  // namespace pdm::api
