// SPDX-License-Identifier: GPL-3.0-or-later
// The planning service (planning/plan_service.h) that `pdm plan`, the public API, the station's plan job and
// the decision maker run: it must give each caller the route it got when it called the planner itself, rank
// candidates by the one tie rule (the planner's answer first, then reward, failures, margin), and report
// what ended the search. Call budgets keep every run short and independent of the machine's speed.
#include "planning/plan_service.h"

#include <gtest/gtest.h>

#include "pdm/error.h"
#include "pdm/plan.h"
#include "pdm/scenario.h"
#include "support/test_scenarios.h"
#include "uncertainty/chance_constrained_problem.h"

namespace pdm {
namespace {

constexpr long kCalls = 300;

PlanServiceRequest requestFor(std::shared_ptr<const ReplanningProblem> problem, const std::string& planner) {
  PlanServiceRequest req;
  req.problem = std::move(problem);
  req.planner = planner;
  req.max_calls = kCalls;
  return req;
}

// What every caller did before the service: the planner from the registry, solved under the same budget.
PlanResult solveDirectly(const std::shared_ptr<const ReplanningProblem>& problem,
                         const std::string& planner) {
  const PlannerRegistry registry = makePlannerRegistry();
  return registry.create(planner, registry.paramsFor(planner))
      ->solve(problem, StopCondition::maxCalls(kCalls), nullptr);
}

void expectSameSearch(const PlanResult& service, const PlanResult& direct, const std::string& label) {
  EXPECT_EQ(service.has_solution, direct.has_solution) << label;
  EXPECT_EQ(service.best_route, direct.best_route) << label;
  EXPECT_EQ(service.best_reward, direct.best_reward) << label;
  EXPECT_EQ(service.status, direct.status) << label;
  EXPECT_EQ(service.counters.calls, direct.counters.calls) << label;
  EXPECT_EQ(service.candidates.size(),
            direct.candidates.size() +
                (service.has_solution &&
                 std::none_of(direct.candidates.begin(), direct.candidates.end(),
                              [&](const Candidate& c) { return c.route == direct.best_route; })))
      << label;
}

// No candidate after row 1 is strictly better than one above it (the margin rule of route_score.h).
void expectRanked(const PlanResult& r, const std::string& label) {
  if (!r.has_solution) return;
  ASSERT_FALSE(r.candidates.empty()) << label;
  EXPECT_EQ(r.candidates.front().route, r.best_route) << label;
  for (std::size_t i = 2; i < r.candidates.size(); ++i) {
    const Candidate& a = r.candidates[i - 1];
    const Candidate& b = r.candidates[i];
    EXPECT_FALSE(
        scoreBetter({b.reward, b.failures, b.margin}, {a.reward, a.failures, a.margin}, TieRule::Margin))
        << label << ": row " << i + 1;
  }
}

TEST(PlanService, GivesEveryPlannerTheRouteItFindsWhenCalledDirectly) {
  const auto problem = buildReplanningProblem(test::bundledScenario("paper-07wp"));
  for (const std::string& name : makePlannerRegistry().names()) {
    const PlanServiceResult run = runPlan(requestFor(problem, name));
    EXPECT_EQ(run.planner, name);
    EXPECT_EQ(run.result.planner, name);
    EXPECT_EQ(run.problem, problem) << name << ": the deterministic problem is solved as given";
    expectSameSearch(run.result, solveDirectly(problem, name), name);
    expectRanked(run.result, name);
  }
}

TEST(PlanService, RiskAwareOnTheScenariosSamplesAsTheChanceProblemDirectly) {
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  ASSERT_TRUE(s.uncertainty);
  const auto nominal = buildReplanningProblem(s);
  ChanceOptions chance;
  chance.samples = 8;
  chance.risk = 0.2;
  chance.seed = 5;
  for (const std::string name : {"bt", "exact"}) {
    PlanServiceRequest req = requestFor(nominal, name);
    req.uncertainty = *s.uncertainty;
    req.chance = chance;
    const PlanServiceResult run = runPlan(req);
    ASSERT_TRUE(run.problem->chance);
    EXPECT_EQ(run.problem->chance->samples.size(), 8u);
    EXPECT_EQ(run.problem->chance->allowed, 1);  // floor(0.2 x 8)
    expectSameSearch(run.result,
                     solveDirectly(chanceConstrainedProblem(nominal, *s.uncertainty, chance), name), name);
    expectRanked(run.result, name);
  }
}

TEST(PlanService, PlansOnTheCallersSamplesAsTheDecisionMakerDid) {
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  const auto nominal = buildReplanningProblem(s);
  // The decision maker draws its own samples (the belief's particles); any set of problems will do here.
  const auto drawn = chanceConstrainedProblem(nominal, *s.uncertainty, ChanceOptions{6, 0.2, 3, 1});
  auto samples = std::make_shared<ChanceConstraint>(*drawn->chance);
  PlanServiceRequest req = requestFor(nominal, "beam");
  req.chance_samples = samples;
  const PlanServiceResult run = runPlan(req);
  EXPECT_EQ(run.problem->chance, samples);
  auto before = std::make_shared<ReplanningProblem>(*nominal);  // what decision_maker.cpp built itself
  before->chance = samples;
  expectSameSearch(run.result, solveDirectly(before, "beam"), "beam on given samples");

  req.chance = ChanceOptions{};
  EXPECT_THROW((void)runPlan(req), ConfigurationError) << "chance options and chance samples at once";
}

TEST(PlanService, RanksTiesOneWayThePlannersAnswerFirst) {
  // Two routes of equal reward: the paper's rule kept the first found (B, the smaller margin) as best_route,
  // the margin rule ranks A first. Row 1 must be B (the answer every caller prints), then A, then the rest.
  PlanResult r;
  r.has_solution = true;
  r.tie_rule = TieRule::FirstFound;
  Candidate a{{2, 1}, true};
  a.reward = 40;
  a.margin = 0.3;
  Candidate b{{3, 1}, true};
  b.reward = 40;
  b.margin = 0.1;
  Candidate c{{4, 1}, true};
  c.reward = 20;
  c.margin = 0.5;
  r.best = b;
  r.best_route = b.route;
  r.best_reward = b.reward;
  r.candidates = {a, b, c};
  rankCandidates(r);
  ASSERT_EQ(r.candidates.size(), 3u);
  EXPECT_EQ(r.candidates[0].route, b.route);
  EXPECT_EQ(r.candidates[1].route, a.route);
  EXPECT_EQ(r.candidates[2].route, c.route);
  rankCandidates(r);  // ranking a ranked list changes nothing
  EXPECT_EQ(r.candidates[0].route, b.route);
  EXPECT_EQ(r.candidates[1].route, a.route);

  // A best route missing from the list (it holds the top 20 only) is put first, the others kept.
  r.candidates = {a, c};
  rankCandidates(r);
  ASSERT_EQ(r.candidates.size(), 3u);
  EXPECT_EQ(r.candidates[0].route, b.route);
  EXPECT_EQ(r.candidates[1].route, a.route);

  // Without a solution there is no answer to put first.
  PlanResult none;
  none.candidates = {c, a};
  rankCandidates(none);
  EXPECT_EQ(none.candidates[0].route, c.route);
}

TEST(PlanService, ThePublicApiRanksCandidatesAsTheService) {
  const std::string path = std::string(PDM_SOURCE_DIR) + "/scenarios/paper-07wp.json";
  for (const std::string name : {"bt", "pf", "exact"}) {
    api::PlanRequest req;
    req.scenario = api::loadScenario(path);
    req.planner = name;
    req.max_calls = kCalls;
    const api::PlanReport report = api::plan(req);
    const PlanServiceResult run =
        runPlan(requestFor(buildReplanningProblem(test::bundledScenario("paper-07wp")), name));
    ASSERT_EQ(report.candidates.size(), run.result.candidates.size()) << name;
    for (std::size_t i = 0; i < report.candidates.size(); ++i)
      EXPECT_EQ(report.candidates[i].route, run.result.candidates[i].route) << name << " row " << i + 1;
    EXPECT_EQ(report.route, run.result.best_route) << name;
    EXPECT_EQ(report.visited, run.visited) << name;
  }
}

TEST(PlanService, SaysWhatEndedTheSearch) {
  const auto problem = buildReplanningProblem(test::bundledScenario("paper-10wp"));
  PlanServiceRequest req = requestFor(problem, "exact");
  req.max_calls = 5;  // far fewer than the exact search needs on 10 waypoints
  EXPECT_EQ(runPlan(req).termination, PlanTermination::CallLimit);

  req.max_calls.reset();
  req.max_legs = 3;
  EXPECT_EQ(runPlan(req).termination, PlanTermination::LegLimit);

  req.max_legs.reset();
  req.max_calls = kCalls;
  req.stop.requestStop();  // a Cancel before the search starts
  EXPECT_EQ(runPlan(req).termination, PlanTermination::Cancelled);
}

TEST(PlanService, ForwardsProgressToTheCallersSink) {
  struct Counting : ProgressSink {
    int reports = 0;
    void report(const ProgressReport&) override { ++reports; }
  } sink;
  PlanServiceRequest req = requestFor(buildReplanningProblem(test::bundledScenario("paper-07wp")), "bt");
  req.progress = &sink;
  const PlanServiceResult run = runPlan(req);
  EXPECT_GE(sink.reports, 1);  // at least the final report every search makes
  EXPECT_NE(run.termination, PlanTermination::Cancelled);
}

TEST(PlanService, EvaluatesTheChosenRouteOutOfSampleIndependentlyOfThreads) {
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  PlanServiceRequest req = requestFor(buildReplanningProblem(s), "bt");
  req.uncertainty = *s.uncertainty;
  req.evaluation = PlanEvaluation{12, 4, 1};
  const PlanServiceResult one = runPlan(req);
  ASSERT_TRUE(one.result.has_solution);
  ASSERT_TRUE(one.eval);
  EXPECT_EQ(one.eval->samples, 12);
  req.evaluation->threads = 2;
  const PlanServiceResult two = runPlan(req);
  ASSERT_TRUE(two.eval);
  EXPECT_EQ(*two.eval->failures, *one.eval->failures);
  EXPECT_EQ(*two.eval->p_failure_upper, *one.eval->p_failure_upper);
}

TEST(PlanService, ResolvesPlannerNames) {
  const PlannerRegistry registry = makePlannerRegistry();
  EXPECT_EQ(resolvePlanner(registry, ""), registry.default_planner);
  EXPECT_EQ(resolvePlanner(registry, "pf"), "pf");
  try {
    (void)resolvePlanner(registry, "nosuch");
    FAIL() << "an unknown planner must throw";
  } catch (const ConfigurationError& e) {
    EXPECT_EQ(e.where(), "planner");
    EXPECT_NE(std::string(e.what()).find("unknown planner 'nosuch' (available: bt,"), std::string::npos)
        << e.what();
  }
  // The seed reaches only a planner that declares one; the values by name win over it.
  const PlannerParams pf = plannerParams(registry, "pf", std::string("9"), {{"particles", "7"}});
  EXPECT_EQ(pf.getInt("seed"), 9);
  EXPECT_EQ(pf.getInt("particles"), 7);
  EXPECT_FALSE(declaresParam(plannerParams(registry, "bt", std::string("9"), {}), "seed"));
  EXPECT_THROW((void)plannerParams(registry, "pf", std::nullopt, {{"particles", "x"}}), ConfigurationError);
}

}  // namespace
}  // namespace pdm
