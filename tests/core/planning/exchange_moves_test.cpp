// SPDX-License-Identifier: GPL-3.0-or-later
// The exchange neighbourhood of alns's descent: every move swaps one visited waypoint for an unvisited one
// worth more, is priced as the model prices its route, respects the capacity, comes cheapest first, and
// leaves the route it was given as it was.
#include "planning/exchange_moves.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "mission/replanning_problem.h"
#include "planning/route_energy_model.h"
#include "planning/unvisited_candidates.h"
#include "support/test_scenarios.h"

namespace pdm {

TEST(ExchangeMoves, SwapOneWaypointForABetterOneCheapestFirstWithinTheCapacity) {
  const auto problem = buildReplanningProblem(test::bundledScenario("preflight-20wp-s1"));
  const RouteEnergyModel model(*problem);
  LegMemo memo(model);
  PlannedRoute plan(memo, problem->home_id);
  // A route alns's walkers settle on (reward 1005): waypoint 11 (31) where 17 (49) would fly as well.
  const std::vector<int> body = {5, 19, 11, 12, 18, 16, 8, 14, 2, 15, 10, 13, 7, 3, 9, 20};
  plan.set(body);
  const double energy_j = plan.energy();
  auto reward = [&](int id) { return problem->scenario.findWaypoint(id)->reward; };
  const std::vector<int> open = unvisitedCandidates(problem->candidates, body);
  long reorders = 0;
  auto count_reorders = [&](PlannedRoute&) { ++reorders; };
  const std::vector<ExchangeMove> all = exchangeMoves(plan, open, reward, count_reorders, 1e300, 1000);
  EXPECT_EQ(plan.body(), body);  // the scratch route is given back as it was
  EXPECT_DOUBLE_EQ(plan.energy(), energy_j);
  ASSERT_FALSE(all.empty());
  EXPECT_GT(reorders, 0);
  bool found_17_for_11 = false;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const ExchangeMove& m = all[k];
    ASSERT_EQ(m.body.size(), body.size());
    std::vector<int> in, out;
    for (int id : m.body)
      if (std::find(body.begin(), body.end(), id) == body.end()) in.push_back(id);
    for (int id : body)
      if (std::find(m.body.begin(), m.body.end(), id) == m.body.end()) out.push_back(id);
    ASSERT_EQ(in.size(), 1u);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_NE(std::find(open.begin(), open.end(), in[0]), open.end());
    EXPECT_DOUBLE_EQ(m.reward_gain, reward(in[0]) - reward(out[0]));
    EXPECT_GT(m.reward_gain, 0.0);
    PlannedRoute priced(memo, problem->home_id);
    priced.set(m.body);
    EXPECT_NEAR(m.energy_j, priced.energy(), 1e-9 * priced.energy());
    if (k > 0) {
      EXPECT_LE(all[k - 1].energy_j, m.energy_j);
    }
    if (in[0] == 17 && out[0] == 11) found_17_for_11 = true;
  }
  EXPECT_TRUE(found_17_for_11);
  // A capacity keeps the moves priced within it, the same ones in the same order; a cap on their number
  // keeps the cheapest.
  const double capacity_j = all[all.size() / 2].energy_j;
  const std::vector<ExchangeMove> within =
      exchangeMoves(plan, open, reward, count_reorders, capacity_j, 1000);
  ASSERT_FALSE(within.empty());
  ASSERT_LT(within.size(), all.size());
  for (std::size_t k = 0; k < within.size(); ++k) {
    EXPECT_LE(within[k].energy_j, capacity_j);
    EXPECT_EQ(within[k].body, all[k].body);
  }
  const std::vector<ExchangeMove> two = exchangeMoves(plan, open, reward, count_reorders, 1e300, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].body, all[1].body);
}

}  // namespace pdm
