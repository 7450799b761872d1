// SPDX-License-Identifier: GPL-3.0-or-later
// Arc pricing in the orienteering LP (planning/orienteering_lp.h, planning/orienteering_pricing.h): on random
// kinematic instances (support/random_orienteering_scenario.h) an LP that starts with two arcs per node and
// prices the rest reaches the root bound of the LP with every arc; its branch and bound still proves the
// Held-Karp optimum (reduced-cost fixing of absent arcs included); and a bound cut short after its first
// solve, when most arcs have no column, still bounds the optimum, because it counts the absent arcs too.
// Deterministic: no clock, no threads.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mission/point_distance.h"
#include "planning/orienteering_bnb.h"
#include "planning/orienteering_lp.h"
#include "planning/orienteering_pricing.h"
#include "support/random_orienteering_scenario.h"

namespace pdm {
namespace {

struct PricedCase {
  int n, end_id;
  double budget;
  std::uint64_t seed;
};
// Paths to another end and cycles (end 1), budgets that bind at a third to a half of the points.
constexpr PricedCase kPricedCases[] = {{14, 2, 180, 31}, {14, 1, 220, 32}, {15, 7, 200, 33},
                                       {13, 1, 160, 34}, {15, 3, 260, 35}, {14, 9, 240, 36}};

struct PricedInstance {
  std::vector<double> reward, length;
  std::size_t end = 0;
  double budget = 0.0, optimum = 0.0;
};

PricedInstance pricedInstance(const PricedCase& c) {
  const Scenario s = test::randomOrienteeringScenario(c.n, c.end_id, c.budget, c.seed);
  PricedInstance in;
  for (const Waypoint& w : s.waypoints) in.reward.push_back(w.reward);
  in.length = legLengthTable(s);
  in.end = static_cast<std::size_t>(c.end_id - 1);
  in.budget = c.budget;
  in.optimum = test::kinematicOptimum(s);
  return in;
}

// Pricing on (from 2 nodes, `per_node` cheapest arcs per node to start with) or off.
std::unique_ptr<OrienteeringLp> pricedLp(const PricedInstance& in, bool priced, std::size_t per_node = 2) {
  OrienteeringLp::Options o;
  o.pricing_from_nodes = priced ? 0 : std::numeric_limits<std::size_t>::max();
  o.arcs_per_node = per_node;
  return std::make_unique<OrienteeringLp>(in.reward, std::vector<OrienteeringLp::Resource>{{in.length}},
                                          in.end, o);
}

OrienteeringLp::Query pricedRoot(const PricedInstance& in) {
  OrienteeringLp::Query q;
  q.start = 0;
  q.open.assign(in.reward.size(), 1);
  q.capacity = {in.budget};
  q.max_rounds = 400;
  q.tailing = 0.0;
  return q;
}

}  // namespace

TEST(OrienteeringPricing, PricedRootBoundEqualsTheFullLps) {
  int priced_arcs = 0;
  for (const PricedCase& c : kPricedCases) {
    SCOPED_TRACE("seed " + std::to_string(c.seed));
    const PricedInstance in = pricedInstance(c);
    const auto full = pricedLp(in, false);
    const auto priced = pricedLp(in, true);
    ASSERT_FALSE(full->priced());
    ASSERT_TRUE(priced->priced());
    EXPECT_LT(priced->columns(), full->columns()) << "the priced LP starts with fewer arcs";
    const OrienteeringLp::Result a = full->solve(pricedRoot(in));
    const OrienteeringLp::Result b = priced->solve(pricedRoot(in));
    ASSERT_TRUE(a.solved && b.solved);
    EXPECT_TRUE(a.converged);
    EXPECT_TRUE(b.converged);
    // Both cut loops end with no violated cut, so both are the LP over the same families of cuts; their
    // pools differ (different vertices are separated), hence a tolerance of the cuts' violation threshold
    // (1e-4 per cut) rather than the solver's.
    EXPECT_NEAR(b.bound, a.bound, 1e-3 * std::max(1.0, std::abs(a.bound)));
    EXPECT_GE(b.bound, in.optimum - 1e-6);
    EXPECT_LE(priced->columns(), full->columns());
    priced_arcs += b.arcs_priced;
    EXPECT_EQ(a.arcs_priced, 0) << "the full LP prices nothing";
  }
  EXPECT_GT(priced_arcs, 0) << "the cases must make the LP price arcs in";
}

TEST(OrienteeringPricing, PricedSearchProvesTheHeldKarpOptimum) {
  int branched = 0;
  for (const PricedCase& c : kPricedCases) {
    SCOPED_TRACE("seed " + std::to_string(c.seed));
    const PricedInstance in = pricedInstance(c);
    const auto whole = [](double b) { return std::floor(b + 1e-6 * std::max(1.0, std::abs(b))); };
    // Floors just below the optimum (the fixing closes the most, absent arcs included), further, none.
    for (const double floor :
         {in.optimum - 1.0, in.optimum - 5.0, -std::numeric_limits<double>::infinity()}) {
      SCOPED_TRACE("floor " + std::to_string(floor));
      const auto lp = pricedLp(in, true);
      OrienteeringBranchAndBound bnb(*lp);
      OrienteeringLp::Query q = pricedRoot(in);
      q.max_rounds = 40;
      const OrienteeringBranchAndBound::Answer a = bnb.solve(q, floor, 100000, whole);
      EXPECT_TRUE(a.complete);
      EXPECT_EQ(a.bound, in.optimum);
      branched += a.nodes > 1 ? 1 : 0;
    }
  }
  EXPECT_GE(branched, 4) << "the cases must exercise the branching, not only the root";
}

TEST(OrienteeringPricing, ABoundCutShortStillBoundsTheOptimum) {
  for (const PricedCase& c : kPricedCases) {
    SCOPED_TRACE("seed " + std::to_string(c.seed));
    const PricedInstance in = pricedInstance(c);
    // No cheap arcs to start with: the first LP has only the arcs out of the start and into the end, so
    // its paths visit one waypoint, and only the absent arcs' terms lift the bound to the optimum.
    const auto lp = pricedLp(in, true, 0);
    const std::size_t columns_before = lp->columns();
    OrienteeringLp::Query q = pricedRoot(in);
    q.stop_requested = [] { return true; };  // after the first solve
    const OrienteeringLp::Result r = lp->solve(q);
    ASSERT_TRUE(r.solved);
    EXPECT_EQ(r.rounds, 1);
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(lp->columns(), columns_before + static_cast<std::size_t>(r.arcs_priced))
        << "only the start's arcs went in";
    EXPECT_GE(r.bound, in.optimum - 1e-6) << "the absent arcs count in the bound";
    EXPECT_FALSE(r.integral);
    const OrienteeringLp::Result quick = lp->quickBound(pricedRoot(in));
    ASSERT_TRUE(quick.solved);
    EXPECT_GE(quick.bound, in.optimum - 1e-6);
    // The same LP, its cut pool and columns grown on a tighter budget first (so the restricted LP is
    // tight and the arcs a longer path needs are absent): cut short on the whole budget.
    const auto warm = pricedLp(in, true);
    OrienteeringLp::Query tight = pricedRoot(in);
    tight.capacity = {in.budget / 3.0};
    ASSERT_TRUE(warm->solve(tight).converged);
    const OrienteeringLp::Result w = warm->solve(q);
    ASSERT_TRUE(w.solved);
    EXPECT_GE(w.bound, in.optimum - 1e-6) << "the absent arcs count in the bound";
    // The same cut short through the branch and bound (stopped after its root).
    const auto lp2 = pricedLp(in, true);
    OrienteeringBranchAndBound bnb(*lp2);
    const OrienteeringBranchAndBound::Answer a =
        bnb.solve(q, -std::numeric_limits<double>::infinity(), 100000, [](double b) { return b; });
    EXPECT_FALSE(a.complete);
    EXPECT_GE(a.bound, in.optimum - 1e-6);
  }
}

// The reduced cost of an arc without a column is what a column would have: d = -pi_out(i) - pi_in(j) -
// cost pi_r - the multipliers of the cuts holding it.
TEST(OrienteeringPricing, ReducedCostsOfAbsentArcsFollowTheirRows) {
  const std::size_t n = 3;
  const std::vector<double> cost{0, 2, 3, 4, 0, 5, 6, 7, 0};
  const std::vector<char> candidate{0, 1, 1, 1, 0, 1, 1, 1, 0};
  ArcDuals duals;
  duals.out = {1.0, 2.0, 3.0};
  duals.in = {0.5, 0.25, 0.125};
  duals.resource = {0.1};
  const std::vector<char> s01{1, 1, 0};
  duals.cuts.push_back({&s01, true, 0.01});   // arcs 0->1 and 1->0
  duals.cuts.push_back({&s01, false, 0.02});  // arcs 2->0 and 2->1
  const std::vector<double> d = arcReducedCosts(n, {&cost}, candidate, duals);
  EXPECT_DOUBLE_EQ(d[0 * n + 1], -1.0 - 0.25 - 0.2 - 0.01);
  EXPECT_DOUBLE_EQ(d[1 * n + 0], -2.0 - 0.5 - 0.4 - 0.01);
  EXPECT_DOUBLE_EQ(d[0 * n + 2], -1.0 - 0.125 - 0.3);
  EXPECT_DOUBLE_EQ(d[2 * n + 0], -3.0 - 0.5 - 0.6 - 0.02);
  EXPECT_DOUBLE_EQ(d[2 * n + 1], -3.0 - 0.25 - 0.7 - 0.02);
  EXPECT_DOUBLE_EQ(d[0], 0.0) << "not a candidate";
  const std::vector<char> start = initialArcs(n, cost, candidate, 2, 1, {});
  EXPECT_EQ(start, (std::vector<char>{0, 1, 1, 1, 0, 1, 1, 0, 0}))
      << "every arc into the end, each node's cheapest out and in";
  const std::vector<std::size_t> add = arcsToPrice({0, 0.5, 0.2, 0, 0, 0.9, 0, 0, 0}, candidate, 0.1, 2);
  EXPECT_EQ(add, (std::vector<std::size_t>{1, 5})) << "the two largest reduced costs above the tolerance";
}

}  // namespace pdm
