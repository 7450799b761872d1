// SPDX-License-Identifier: GPL-3.0-or-later
// Mirror symmetry (planning/orienteering_symmetry.h) and the orbital branching it allows in the LP branch
// and bound (planning/orienteering_bnb.h): the mirror of an instance built mirror-symmetric is found and
// keeps every reward and cost; none is reported where one reward or one point breaks it; and on
// mirror-symmetric random instances (a path between two points of the axis, and a cycle) the search that
// branches on orbits proves the Held-Karp optimum whatever the floor, as the one without does.
// Deterministic: no clock, no threads.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mission/seeded_random.h"
#include "planning/orienteering_bnb.h"
#include "planning/orienteering_lp.h"
#include "planning/orienteering_symmetry.h"
#include "support/held_karp.h"

namespace pdm {
namespace {

struct MirrorInstance {
  std::size_t n = 0, end = 0;
  std::vector<double> reward, length;  // length n x n
  double budget = 0.0;
};

// The start (point 0) and, for a path, the end (point 1) on the axis x = 50; `pairs` pairs of points
// (50 - d, y), (50 + d, y) with one reward each, and `on_axis` points on the axis; EUC_2D (nearest integer),
// so mirrored legs round alike.
MirrorInstance mirrorInstance(std::size_t pairs, std::size_t on_axis, bool cycle, double budget,
                              std::uint64_t seed) {
  SeededRandom rng(seed);
  std::vector<double> x{50.0}, y{5.0}, reward{0.0};
  if (!cycle) {
    x.push_back(50.0);
    y.push_back(95.0);
    reward.push_back(0.0);
  }
  for (std::size_t k = 0; k < on_axis; ++k) {
    x.push_back(50.0);
    y.push_back(std::floor(rng.uniform(10.0, 90.0)));
    reward.push_back(static_cast<double>(rng.uniformInt(1, 9)));
  }
  for (std::size_t k = 0; k < pairs; ++k) {
    const double d = std::floor(rng.uniform(1.0, 50.0)), h = std::floor(rng.uniform(0.0, 100.0));
    const double r = static_cast<double>(rng.uniformInt(1, 9));
    for (double sign : {-1.0, 1.0}) {
      x.push_back(50.0 + sign * d);
      y.push_back(h);
      reward.push_back(r);
    }
  }
  MirrorInstance in;
  in.n = x.size();
  in.end = cycle ? 0 : 1;
  in.reward = reward;
  in.budget = budget;
  in.length.assign(in.n * in.n, 0.0);
  for (std::size_t i = 0; i < in.n; ++i)
    for (std::size_t j = 0; j < in.n; ++j)
      in.length[i * in.n + j] = std::round(std::hypot(x[i] - x[j], y[i] - y[j]));
  return in;
}

}  // namespace

TEST(OrienteeringSymmetry, FindsTheMirrorOfAMirroredInstanceAndNoneWhereItIsBroken) {
  const MirrorInstance in = mirrorInstance(6, 2, false, 250.0, 31);
  const std::vector<std::size_t> sigma = findMirrorSymmetry(in.reward, {in.length}, in.end);
  ASSERT_EQ(sigma.size(), in.n);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < in.n; ++i) {
    EXPECT_EQ(sigma[sigma[i]], i) << "an involution";
    EXPECT_EQ(in.reward[sigma[i]], in.reward[i]);
    for (std::size_t j = 0; j < in.n; ++j)
      EXPECT_EQ(in.length[sigma[i] * in.n + sigma[j]], in.length[i * in.n + j]);
    moved += sigma[i] != i ? 1 : 0;
  }
  EXPECT_GT(moved, 0u) << "not the identity";
  EXPECT_EQ(sigma[in.end], in.end);

  MirrorInstance reward_broken = in;
  reward_broken.reward[in.n - 1] += 1.0;  // one point of a pair no longer worth its image
  const std::vector<std::size_t> other =
      findMirrorSymmetry(reward_broken.reward, {reward_broken.length}, in.end);
  // Another symmetry may exist by chance; whatever is found must be one.
  for (std::size_t i = 0; i < other.size(); ++i)
    EXPECT_EQ(reward_broken.reward[other[i]], reward_broken.reward[i]);
  EXPECT_TRUE(other.empty() || other[in.n - 1] == in.n - 1) << "the broken point has no image but itself";

  MirrorInstance moved_point = in;  // one leg a metre longer: no mirror keeps every cost
  for (std::size_t j = 0; j < in.n; ++j)
    if (j != in.n - 1) {
      moved_point.length[(in.n - 1) * in.n + j] += 1.0;
      moved_point.length[j * in.n + in.n - 1] += 1.0;
    }
  const std::vector<std::size_t> none = findMirrorSymmetry(moved_point.reward, {moved_point.length}, in.end);
  for (std::size_t i = 0; i < none.size(); ++i)
    for (std::size_t j = 0; j < in.n; ++j)
      EXPECT_EQ(moved_point.length[none[i] * in.n + none[j]], moved_point.length[i * in.n + j]);
}

TEST(OrienteeringSymmetry, OrbitalBranchingProvesTheHeldKarpOptimumWhateverTheFloor) {
  struct MirrorCase {
    std::size_t pairs, on_axis;
    bool cycle;
    double budget;
    std::uint64_t seed;
  };
  constexpr MirrorCase kMirrorCases[] = {{6, 2, false, 200, 41}, {6, 1, true, 180, 42},
                                         {5, 3, false, 230, 43}, {7, 0, false, 210, 44},
                                         {6, 2, true, 220, 45},  {5, 2, false, 170, 46}};
  int mirrored = 0, branched = 0;
  for (const MirrorCase& c : kMirrorCases) {
    SCOPED_TRACE("seed " + std::to_string(c.seed));
    const MirrorInstance in = mirrorInstance(c.pairs, c.on_axis, c.cycle, c.budget, c.seed);
    const double optimum = test::heldKarpOptimum(in.length, in.reward, in.end, in.budget);
    ASSERT_GT(optimum, 0.0);
    const std::vector<std::size_t> sigma = findMirrorSymmetry(in.reward, {in.length}, in.end);
    ASSERT_EQ(sigma.size(), in.n);
    const auto round = [](double b) { return std::floor(b + 1e-6 * std::max(1.0, std::abs(b))); };
    OrienteeringLp::Query q;
    q.start = 0;
    q.open.assign(in.n, 1);
    q.capacity = {in.budget};
    for (const double floor :
         {optimum - 1.0, optimum - 5.0, -std::numeric_limits<double>::infinity(), optimum}) {
      SCOPED_TRACE("floor " + std::to_string(floor));
      OrienteeringLp lp(in.reward, {{in.length}}, in.end);
      OrienteeringBranchAndBound bnb(lp, sigma);
      const OrienteeringBranchAndBound::Answer a = bnb.solve(q, floor, 100000, round);
      EXPECT_TRUE(a.complete);
      EXPECT_EQ(a.bound, std::max(optimum, floor)) << "the orbits lose no optimum";
      mirrored += a.mirrored ? 1 : 0;
      branched += a.nodes > 1 ? 1 : 0;
    }
  }
  EXPECT_EQ(mirrored, 24) << "every root here is mirror-invariant";
  EXPECT_GE(branched, 8) << "the cases must exercise the branching, not only the root";
}

}  // namespace pdm
