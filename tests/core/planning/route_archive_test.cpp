// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/route_archive.h"

#include <gtest/gtest.h>

#include "support/test_scenarios.h"

namespace pdm {
namespace {

std::shared_ptr<const ReplanningProblem> paper09() {
  static const auto problem = buildReplanningProblem(test::bundledScenario("paper-09wp"));
  return problem;
}

}  // namespace

TEST(RouteArchive, ARepeatedRouteCostsNoSecondCall) {
  SearchContext ctx(paper09(), {}, nullptr, "test");
  RouteArchive archive(ctx);
  const Evaluation* a = archive.evaluate({4, 8, 1});
  ASSERT_NE(a, nullptr);
  const Evaluation* b = archive.evaluate({4, 8, 1});
  EXPECT_EQ(a, b);
  EXPECT_EQ(ctx.evaluator().counters().calls, 1);
  EXPECT_TRUE(a->feasible);
  EXPECT_TRUE(ctx.hasSolution());  // offered to the context
}

TEST(RouteArchive, MarginIsTheShareOfTheTighterBudgetLeft) {
  SearchContext ctx(paper09(), {}, nullptr, "test");
  RouteArchive archive(ctx);
  EXPECT_DOUBLE_EQ(archive.margin(ctx.problem().start), 1.0);
  const Evaluation* home = archive.evaluate({1});
  const Evaluation* longer = archive.evaluate({4, 8, 7, 9, 1});
  ASSERT_TRUE(home && longer && home->feasible && longer->feasible);
  EXPECT_LT(archive.margin(*home), 1.0);
  EXPECT_LT(archive.margin(*longer), archive.margin(*home));  // more flying, less left
  EXPECT_DOUBLE_EQ(archive.margin(Evaluation{}), -1.0);
}

TEST(RouteArchive, RanksFeasibleRoutesByRewardThenMargin) {
  SearchContext ctx(paper09(), {}, nullptr, "test");
  RouteArchive archive(ctx);
  for (const std::vector<int>& r : {std::vector<int>{1}, {4, 1}, {4, 8, 7, 9, 1}, {8, 4, 1}, {4, 8, 1}})
    ASSERT_NE(archive.evaluate(r), nullptr);
  const auto best = archive.best(10);
  ASSERT_EQ(best.size(), archive.feasibleCount());
  for (std::size_t i = 1; i < best.size(); ++i) {
    EXPECT_GE(best[i - 1].reward, best[i].reward);
    if (best[i - 1].reward == best[i].reward) {
      EXPECT_GE(best[i - 1].margin, best[i].margin);
    }
  }
  EXPECT_EQ(archive.best(1).size(), 1u);
  EXPECT_TRUE(archive.markPolished({4, 1}));
  EXPECT_FALSE(archive.markPolished({4, 1}));
}

TEST(RouteArchive, NothingIsEvaluatedOnceTheSearchMustStop) {
  SearchContext ctx(paper09(), StopCondition::maxCalls(1), nullptr, "test");
  RouteArchive archive(ctx);
  ASSERT_NE(archive.evaluate({1}), nullptr);
  EXPECT_NE(archive.evaluate({1}), nullptr);  // a repeat is free
  EXPECT_EQ(archive.evaluate({4, 1}), nullptr);
  Evaluation e;
  EXPECT_FALSE(archive.evaluatePrefix({4}, e));
  EXPECT_EQ(ctx.evaluator().counters().calls, 1);
  EXPECT_EQ(ctx.evaluator().counters().legs, 1);
}

}  // namespace pdm
