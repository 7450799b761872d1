// SPDX-License-Identifier: GPL-3.0-or-later
// The reduced-cost fixing bounds of the orienteering LP (planning/orienteering_lp.h) and the cover
// separation it runs (planning/orienteering_cuts.h), against enumeration: on random instances (EUC_2D
// lengths, paths to another end and cycles) the bound for the paths that skip a node (Result::node_out,
// with which the branch and bound forces nodes in) and the one for the paths that visit it (node_in,
// with which it closes them) are at least the Held-Karp optimum of those paths, after a full cut loop and
// after one cut short; and the triples the separation reports as covers are exactly those no path fits.
// Deterministic: no clock, no threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "mission/seeded_random.h"
#include "planning/orienteering_cuts.h"
#include "planning/orienteering_lp.h"
#include "support/held_karp.h"
#include "support/random_op_instance.h"

namespace pdm {
namespace {

using FixingInstance = test::RandomOpInstance;

FixingInstance fixingInstance(std::size_t n, std::size_t end, double budget, std::uint64_t seed) {
  return test::randomOpInstance(n, end, budget, 1.0, seed);
}

// The best path that skips node i (its legs too long to fit), and the best that visits it (its reward so
// large that the optimum takes it whenever some path can); -inf when there is none. Rewards of the start's
// completion only (the start's is 0).
double bestSkipping(const FixingInstance& in, std::size_t i) {
  std::vector<double> length = in.length;
  for (std::size_t j = 0; j < in.n; ++j) length[i * in.n + j] = length[j * in.n + i] = 1e12;
  return test::heldKarpOptimum(length, in.reward, in.end, in.budget);
}

double bestVisiting(const FixingInstance& in, std::size_t i) {
  constexpr double kLure = 1e6;
  std::vector<double> reward = in.reward;
  reward[i] += kLure;
  const double best = test::heldKarpOptimum(in.length, reward, in.end, in.budget);
  return best > kLure / 2 ? best - kLure : -std::numeric_limits<double>::infinity();
}

struct FixingCase {
  std::size_t n, end;
  double budget;
  std::uint64_t seed;
};
constexpr FixingCase kFixingCases[] = {
    {11, 1, 170, 41}, {12, 0, 210, 42}, {12, 3, 190, 43}, {11, 0, 160, 44}};

}  // namespace

TEST(OrienteeringLpFixing, NodeBoundsHoldForThePathsThatSkipOrVisitTheNode) {
  int forcing = 0;  // nodes whose skip bound is below the LP's bound (where forcing can act)
  for (const FixingCase& c : kFixingCases) {
    const FixingInstance in = fixingInstance(c.n, c.end, c.budget, c.seed);
    for (const int rounds : {1, 200}) {
      SCOPED_TRACE("seed " + std::to_string(c.seed) + " rounds " + std::to_string(rounds));
      OrienteeringLp lp(in.reward, {{in.length}}, in.end);
      OrienteeringLp::Query q;
      q.start = 0;
      q.open.assign(in.n, 1);
      q.capacity = {in.budget};
      q.max_rounds = rounds;
      q.tailing = 0.0;
      const OrienteeringLp::Result r = lp.solve(q);
      ASSERT_TRUE(r.solved && r.feasible);
      ASSERT_EQ(r.node_out.size(), in.n);
      ASSERT_EQ(r.node_in.size(), in.n);
      for (std::size_t i = 1; i < in.n; ++i) {
        if (i == in.end) continue;
        SCOPED_TRACE("node " + std::to_string(i));
        EXPECT_GE(r.node_out[i], bestSkipping(in, i) - 1e-6) << "the skip bound bounds the paths that skip";
        EXPECT_GE(r.node_in[i], bestVisiting(in, i) - 1e-6) << "the visit bound bounds the paths that visit";
        forcing += r.node_out[i] < r.bound - 1e-6 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(forcing, 0)
      << "some node must have a skip bound below the relaxation's, or the test tests little";
}

TEST(OrienteeringCuts, TripleCoversAreExactlyTheTriplesNoPathFits) {
  for (const std::uint64_t seed : {51u, 52u, 53u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const FixingInstance in = fixingInstance(12, 1, 0.0, seed);
    std::vector<double> sp = in.length;
    for (std::size_t k = 0; k < in.n; ++k)
      for (std::size_t i = 0; i < in.n; ++i)
        for (std::size_t j = 0; j < in.n; ++j)
          sp[i * in.n + j] = std::min(sp[i * in.n + j], sp[i * in.n + k] + sp[k * in.n + j]);
    // A capacity every pair fits (so the separation goes on to triples), and some triples do not.
    double pairs = 0.0;
    for (std::size_t a = 2; a < in.n; ++a)
      for (std::size_t b = a + 1; b < in.n; ++b)
        pairs = std::max(pairs, leastCostThrough(sp, in.n, 0, 1, {a, b}));
    const double capacity = pairs + 0.5;
    std::set<std::vector<std::size_t>> expected;
    for (std::size_t a = 2; a < in.n; ++a)
      for (std::size_t b = a + 1; b < in.n; ++b)
        for (std::size_t c = b + 1; c < in.n; ++c)
          if (leastCostThrough(sp, in.n, 0, 1, {a, b, c}) > capacity) expected.insert({a, b, c});
    ASSERT_FALSE(expected.empty()) << "the instance must have triple covers";
    const std::vector<double> y(in.n, 0.9);
    std::set<std::vector<std::size_t>> found;
    for (std::vector<std::size_t> s : separateCovers(in.n, y, 0, 1, {sp}, {capacity}, 1e-4, 100000)) {
      std::sort(s.begin(), s.end());
      found.insert(s);
    }
    EXPECT_EQ(found, expected);
  }
}

}  // namespace pdm
