// SPDX-License-Identifier: GPL-3.0-or-later
// The parameter lists alns and lns declare through the one shared list (planning/walker_search_params.h):
// each planner's names, types, ranges, defaults and help exactly as `pdm plan --param`, the station's
// Planner dock and the public API show them; the shared check keeps each planner's own messages.
#include "planning/walker_search_params.h"

#include <gtest/gtest.h>

#include "planning/alns_planner.h"
#include "planning/lns_planner.h"

namespace pdm {
namespace {

struct Expected {
  const char* name;
  ParamSpec::Type type;
  double min, max;
  const char* default_value;
  const char* help;
};

void expectParams(const PlannerInfo& info, const std::vector<Expected>& expected) {
  ASSERT_EQ(info.params.size(), expected.size()) << info.name;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const ParamSpec& s = info.params[i];
    const Expected& e = expected[i];
    EXPECT_EQ(s.name, e.name) << info.name << " #" << i;
    EXPECT_EQ(s.type, e.type) << info.name << " " << e.name;
    EXPECT_EQ(s.min, e.min) << info.name << " " << e.name;
    EXPECT_EQ(s.max, e.max) << info.name << " " << e.name;
    EXPECT_EQ(s.default_value, e.default_value) << info.name << " " << e.name;
    EXPECT_EQ(s.help, e.help) << info.name << " " << e.name;
    EXPECT_TRUE(s.choices.empty()) << info.name << " " << e.name;
  }
}

constexpr auto kInt = ParamSpec::Type::Int;
constexpr auto kDouble = ParamSpec::Type::Double;
constexpr const char* kWalkersHelp =
    "independent search trajectories, run on the worker threads (the result depends on this, not on the "
    "thread count)";
constexpr const char* kRoundsHelp =
    "rounds at most, one iteration per walker each (0: until `patience` rounds find nothing better)";

TEST(WalkerSearchParams, AlnsDeclaresTheSharedSevenThenRestartAfterWithItsDefaultsAndRanges) {
  expectParams(alnsPlannerInfo(),
               {{"seed", kInt, 0, 1e9, "1", "S, the random seed"},
                {"walkers", kInt, 1, 64, "4", kWalkersHelp},
                {"threads", kInt, 0, 256, "0", "worker threads (0: every hardware thread)"},
                {"rounds", kInt, 0, 1e8, "0", kRoundsHelp},
                {"patience", kInt, 0, 1e8, "0",
                 "rounds without a better route before it stops (0: 1000 + 100 per candidate)"},
                {"removal_share", kDouble, 0.01, 1, "0.3",
                 "a destroy removes 1 .. this share of the route's waypoints"},
                {"noise", kDouble, 0, 0.99, "0.2",
                 "insertion scores are multiplied by a random factor within this share"},
                {"restart_after", kInt, -1, 1e8, "-1",
                 "rounds without a better route after which the walkers start over from new routes, the best "
                 "found kept (-1: a sixth of the patience; 0: never)"}});
}

TEST(WalkerSearchParams, LnsDeclaresItsSevenParametersWithItsDefaultsAndRanges) {
  expectParams(lnsPlannerInfo(),
               {{"seed", kInt, 0, 1e9, "1", "S, the random seed"},
                {"walkers", kInt, 1, 64, "2", kWalkersHelp},
                {"threads", kInt, 0, 256, "0", "worker threads (0: every hardware thread)"},
                {"rounds", kInt, 0, 1e9, "0", kRoundsHelp},
                {"patience", kInt, 0, 1e9, "0",
                 "rounds without a better route before it stops (0: 2000 + 40 per candidate)"},
                {"removal_share", kDouble, 0.01, 1, "0.3",
                 "a destroy removes 1 .. this share of the route's waypoints"},
                {"noise", kDouble, 0, 0.99, "0.25",
                 "insertion ratios are multiplied by a random factor within this share"}});
}

TEST(WalkerSearchParams, ReadsEveryDeclaredValueIntoEitherPlannersOptions) {
  PlannerParams p(alnsPlannerInfo().params);
  p.set("seed", "7");
  p.set("walkers", "3");
  p.set("threads", "2");
  p.set("rounds", "50");
  p.set("patience", "9");
  p.set("removal_share", "0.5");
  p.set("noise", "0.1");
  p.set("restart_after", "11");
  const AlnsPlanner::Options a = AlnsPlanner::optionsFrom(p);
  EXPECT_EQ(a.seed, 7u);
  EXPECT_EQ(a.walkers, 3);
  EXPECT_EQ(a.threads, 2);
  EXPECT_EQ(a.rounds, 50);
  EXPECT_EQ(a.patience, 9);
  EXPECT_EQ(a.removal_share, 0.5);
  EXPECT_EQ(a.noise, 0.1);
  EXPECT_EQ(a.restart_after, 11);
  EXPECT_EQ(a.sync_every, AlnsPlanner::Options{}.sync_every);  // not a declared parameter: untouched
  const LnsPlanner::Options l = LnsPlanner::optionsFrom(PlannerParams(lnsPlannerInfo().params));
  EXPECT_EQ(l.walkers, LnsPlanner::Options{}.walkers);
  EXPECT_EQ(l.noise, LnsPlanner::Options{}.noise);
}

TEST(WalkerSearchParams, EachCheckNamesTheFirstOptionOutOfRange) {
  AlnsPlanner::Options a;
  EXPECT_FALSE(a.problem());
  a.sync_every = -1;
  a.removal_share = 2.0;
  EXPECT_EQ(a.problem(), "sync_every must be >= 0");  // alns checks its own option before the shares
  a.sync_every = 0;
  EXPECT_EQ(a.problem(), "removal_share must be in (0, 1]");
  LnsPlanner::Options l;
  EXPECT_FALSE(l.problem());
  l.walkers = 65;
  EXPECT_EQ(l.problem(), "walkers must be in [1, 64]");
  l.walkers = 1;
  l.noise = 1.0;
  EXPECT_EQ(l.problem(), "noise must be in [0, 1)");
}

}  // namespace
}  // namespace pdm
