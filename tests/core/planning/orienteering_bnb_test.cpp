// SPDX-License-Identifier: GPL-3.0-or-later
// The LP branch and bound (planning/orienteering_bnb.h) proves what enumeration finds: on random
// orienteering instances (EUC_2D lengths, a path to another end and a cycle) the search from the start
// completes with the Held-Karp optimum as its bound when only paths above a floor matter, the floor just
// below the optimum (so that reduced-cost fixing closes every arc and node it can while the optimum must
// survive), far below it, or none; a floor at the optimum is proven unbeatable. The LP without the arcs of
// one optimal route's complement still bounds that route. Deterministic: no clock, no threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mission/point_distance.h"
#include "mission/seeded_random.h"
#include "planning/orienteering_bnb.h"
#include "planning/orienteering_lp.h"
#include "support/held_karp.h"
#include "support/random_op_instance.h"

namespace pdm {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

using Instance = test::RandomOpInstance;

// n points in a 100 x 100 square, integer scores 1..9 (a multiple of `unit`), EUC_2D (nearest integer).
Instance randomInstance(std::size_t n, std::size_t end, double budget, double unit, std::uint64_t seed) {
  return test::randomOpInstance(n, end, budget, unit, seed);
}

double heldKarp(const Instance& in) {
  return test::heldKarpOptimum(in.length, in.reward, in.end, in.budget);
}

OrienteeringLp::Query rootQuery(const Instance& in) {
  OrienteeringLp::Query q;
  q.start = 0;
  q.open.assign(in.n, 1);
  q.capacity = {in.budget};
  return q;
}

struct BnbCase {
  std::size_t n, end;
  double budget, unit;
  std::uint64_t seed;
};
// Paths to another end and cycles; rewards with a common divisor (3) and without.
constexpr BnbCase kBnbCases[] = {{12, 1, 180, 1, 11}, {13, 0, 220, 1, 12}, {14, 1, 200, 3, 13},
                                 {13, 4, 240, 1, 14}, {14, 0, 260, 3, 15}, {15, 1, 230, 1, 16},
                                 {12, 0, 150, 1, 17}, {15, 2, 280, 3, 18}};

}  // namespace

TEST(OrienteeringBranchAndBound, ProvesTheHeldKarpOptimumWhateverTheFloor) {
  int branched = 0;  // searches that went past their root (where the fixing acts)
  for (const BnbCase& c : kBnbCases) {
    SCOPED_TRACE("n " + std::to_string(c.n) + " end " + std::to_string(c.end) + " seed " +
                 std::to_string(c.seed));
    const Instance in = randomInstance(c.n, c.end, c.budget, c.unit, c.seed);
    const double optimum = heldKarp(in);
    ASSERT_GT(optimum, 0.0);
    const auto round = [&](double b) {
      return c.unit * std::floor((b + 1e-6 * std::max(1.0, std::abs(b))) / c.unit);
    };
    for (const double floor : {optimum - c.unit, optimum - 5.0 * c.unit, -kInfinity}) {
      SCOPED_TRACE("floor " + std::to_string(floor));
      OrienteeringLp lp(in.reward, {{in.length}}, in.end);  // a fresh pool: each floor on its own
      OrienteeringBranchAndBound bnb(lp);
      const OrienteeringBranchAndBound::Answer a = bnb.solve(rootQuery(in), floor, 100000, round);
      EXPECT_TRUE(a.complete);
      branched += a.nodes > 1 ? 1 : 0;
      EXPECT_EQ(a.bound, optimum) << "the search found the optimum, and proved nothing beats it";
      EXPECT_GE(a.root.bound, optimum - 1e-6) << "the root relaxation bounds the optimum";
    }
    OrienteeringLp lp(in.reward, {{in.length}}, in.end);
    OrienteeringBranchAndBound bnb(lp);
    const OrienteeringBranchAndBound::Answer at = bnb.solve(rootQuery(in), optimum, 100000, round);
    EXPECT_TRUE(at.complete);
    EXPECT_EQ(at.bound, optimum) << "nothing beats the optimum: the floor itself";
  }
  EXPECT_GE(branched, 6) << "the cases must exercise the branching, not only the root";
}

// The LP of the search without some arcs bounds every path that avoids them: dropping every arc but those
// of a route leaves that route's reward below the bound (and no more than the route collects when the
// route is all the graph has left).
TEST(OrienteeringBranchAndBound, TheLpWithoutArcsStillBoundsThePathsThatAvoidThem) {
  const Instance in = randomInstance(10, 1, 400, 1, 21);
  // A route 0 -> 2 -> 3 -> ... -> 9 -> 1 that fits the budget of 400 on a 100 x 100 square or not: the
  // bound is then for the path, or -inf when it does not fit.
  std::vector<std::size_t> route{0, 2, 3, 4, 5, 1};
  double length = 0.0, reward = 0.0;
  for (std::size_t t = 0; t + 1 < route.size(); ++t) {
    length += in.length[route[t] * in.n + route[t + 1]];
    reward += in.reward[route[t + 1]];
  }
  std::vector<char> drop(in.n * in.n, 1);
  for (std::size_t t = 0; t + 1 < route.size(); ++t) drop[route[t] * in.n + route[t + 1]] = 0;
  OrienteeringLp full(in.reward, {{in.length}}, in.end);
  const std::unique_ptr<OrienteeringLp> only = full.without(drop);
  EXPECT_EQ(only->columns(), in.n + route.size() - 1) << "one column per node and per arc kept";
  OrienteeringLp::Query q = rootQuery(in);
  q.max_rounds = 100;
  q.tailing = 0.0;
  const OrienteeringLp::Result r = only->solve(q);
  ASSERT_TRUE(r.solved);
  if (length <= in.budget) {
    EXPECT_GE(r.bound, reward - 1e-6);
    EXPECT_LE(r.bound, reward + 1e-6) << "the one path left is the relaxation's optimum";
  } else {
    EXPECT_FALSE(r.feasible);
  }
}

}  // namespace pdm

namespace pdm {

// A basis warm-starts only the LP that took it: another LP's is ignored (its solve is the cold one, bound
// for bound and round for round), while the LP's own, taken after a solve of the root, starts a branch of
// it (a node forced in) at an optimum the cold solve of that branch reaches too.
TEST(OrienteeringBranchAndBound, ABasisWarmStartsOnlyItsOwnLp) {
  const Instance in = randomInstance(14, 1, 230, 1, 31);
  OrienteeringLp::Query root = rootQuery(in);
  root.max_rounds = 200;
  root.tailing = 0.0;
  OrienteeringLp other(in.reward, {{in.length}}, in.end), cold(in.reward, {{in.length}}, in.end),
      warm(in.reward, {{in.length}}, in.end);
  ASSERT_TRUE(other.solve(root).solved);
  const OrienteeringLp::Result cold_root = cold.solve(root);
  OrienteeringLp::Query foreign = root;
  foreign.warm_start = other.basis();
  ASSERT_NE(foreign.warm_start, nullptr);
  const OrienteeringLp::Result warm_root = warm.solve(foreign);
  EXPECT_EQ(warm_root.bound, cold_root.bound) << "another LP's basis is ignored";
  EXPECT_EQ(warm_root.rounds, cold_root.rounds);
  ASSERT_TRUE(warm_root.converged);
  // A branch: the fractional node the root branches on, forced in, from the root's basis and cold.
  ASSERT_LT(warm_root.branch_node, in.n) << "the instance must branch on a node";
  OrienteeringLp::Query branch = root;
  branch.forced.assign(in.n, 0);
  branch.forced[warm_root.branch_node] = 1;
  OrienteeringLp fresh(in.reward, {{in.length}}, in.end);
  ASSERT_TRUE(fresh.solve(root).solved);
  const OrienteeringLp::Result from_scratch = fresh.solve(branch);
  branch.warm_start = warm.basis();
  const OrienteeringLp::Result from_basis = warm.solve(branch);
  ASSERT_TRUE(from_basis.converged && from_scratch.converged);
  EXPECT_NEAR(from_basis.bound, from_scratch.bound, 1e-6 * std::max(1.0, from_scratch.bound));
  EXPECT_LE(from_basis.bound, warm_root.bound + 1e-6) << "a branch is worth no more than its root";
}

}  // namespace pdm

namespace pdm {

// Copies of a place (OrienteeringLp::Options::place, as the certificate's heading sectors make them): each
// node but the start and the end in two copies, every arc i -> j into one copy of j (which one by the
// parity of i + j) and out of both copies of i at i -> j's length. Every path of the copies' graph is one of
// the original's and back, so the completed search must give the original's Held-Karp optimum: the place
// rows keep a path from collecting a reward twice (without them it visits both copies of a node), and the
// place-lifted subtour cuts cut off no path. The same floors as above.
TEST(OrienteeringBranchAndBound, CopiesOfAPlaceCollectItsRewardOnce) {
  int doubled = 0;  // instances where the copies' LP without place rows goes above the optimum
  for (const BnbCase& c : kBnbCases) {
    if (c.end == 0) continue;  // a path: the start and the end stay single
    SCOPED_TRACE("n " + std::to_string(c.n) + " seed " + std::to_string(c.seed));
    const Instance in = randomInstance(c.n, c.end, c.budget, c.unit, c.seed);
    const double optimum = heldKarp(in);
    std::vector<std::size_t> first(in.n), place;
    for (std::size_t i = 0; i < in.n; ++i) {
      first[i] = place.size();
      const std::size_t copies = i == 0 || i == in.end ? 1 : 2;
      for (std::size_t k = 0; k < copies; ++k) place.push_back(i);
    }
    const std::size_t n = place.size();
    std::vector<double> reward(n), length(n * n, kInfinity);
    for (std::size_t u = 0; u < n; ++u) {
      reward[u] = in.reward[place[u]];
      for (std::size_t v = 0; v < n; ++v) {
        const std::size_t i = place[u], j = place[v];
        const bool copied = j != 0 && j != in.end;
        if (i != j && (!copied || v - first[j] == (i + j) % 2)) length[u * n + v] = in.length[i * in.n + j];
      }
    }
    const auto round = [&](double b) {
      return c.unit * std::floor((b + 1e-6 * std::max(1.0, std::abs(b))) / c.unit);
    };
    OrienteeringLp::Query q;
    q.start = 0;
    q.open.assign(n, 1);
    q.capacity = {in.budget};
    {
      OrienteeringLp loose(reward, {{length}}, first[in.end]);
      OrienteeringBranchAndBound bnb(loose);
      doubled += bnb.solve(q, -kInfinity, 100000, round).bound > optimum ? 1 : 0;
    }
    for (const double floor : {optimum - c.unit, -kInfinity}) {
      OrienteeringLp::Options o;
      o.place = place;
      OrienteeringLp lp(reward, {{length}}, first[in.end], o);
      OrienteeringBranchAndBound bnb(lp);
      const OrienteeringBranchAndBound::Answer a = bnb.solve(q, floor, 100000, round);
      EXPECT_TRUE(a.complete);
      EXPECT_EQ(a.bound, optimum);
      EXPECT_GE(a.root.bound, optimum - 1e-6);
    }
  }
  EXPECT_GE(doubled, 3) << "without the place rows the copies must pay: the test must be able to fail";
}

}  // namespace pdm
