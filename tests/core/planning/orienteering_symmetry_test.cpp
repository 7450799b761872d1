// SPDX-License-Identifier: GPL-3.0-or-later
// Symmetries (planning/orienteering_symmetry.h) and the orbital branching they allow in the LP branch and
// bound (planning/orienteering_bnb.h): the mirror of an instance built mirror-symmetric is found and keeps
// every reward and cost, none where one reward or one point breaks it; the reversal (and the product) of
// an instance symmetric about two axes; and on such random instances (paths between two points of the
// axis, cycles) the search that branches on orbits proves the Held-Karp optimum whatever the floor.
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
// `both_axes` (a path only): every point also reflected about y = 50, which swaps the start and the end
// (a reversal symmetry besides the mirror).
MirrorInstance mirrorInstance(std::size_t pairs, std::size_t on_axis, bool cycle, double budget,
                              std::uint64_t seed, bool both_axes = false) {
  SeededRandom rng(seed);
  std::vector<double> x{50.0}, y{5.0}, reward{0.0};
  if (!cycle) {
    x.push_back(50.0);
    y.push_back(95.0);
    reward.push_back(0.0);
  }
  for (std::size_t k = 0; k < on_axis; ++k) {
    const double h = std::floor(rng.uniform(10.0, 90.0)), r = static_cast<double>(rng.uniformInt(1, 9));
    for (double v : both_axes ? std::vector<double>{h, 100.0 - h} : std::vector<double>{h}) {
      x.push_back(50.0);
      y.push_back(v);
      reward.push_back(r);
    }
  }
  for (std::size_t k = 0; k < pairs; ++k) {
    const double d = std::floor(rng.uniform(1.0, 50.0)), h = std::floor(rng.uniform(0.0, 100.0));
    const double r = static_cast<double>(rng.uniformInt(1, 9));
    for (double sign : {-1.0, 1.0})
      for (double v : both_axes ? std::vector<double>{h, 100.0 - h} : std::vector<double>{h}) {
        x.push_back(50.0 + sign * d);
        y.push_back(v);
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
  const std::vector<std::size_t> sigma = findMirrorSymmetry(in.reward, {in.length}, 0, in.end, false);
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
      findMirrorSymmetry(reward_broken.reward, {reward_broken.length}, 0, in.end, false);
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
  const std::vector<std::size_t> none =
      findMirrorSymmetry(moved_point.reward, {moved_point.length}, 0, in.end, false);
  for (std::size_t i = 0; i < none.size(); ++i)
    for (std::size_t j = 0; j < in.n; ++j)
      EXPECT_EQ(moved_point.length[none[i] * in.n + none[j]], moved_point.length[i * in.n + j]);
}

TEST(OrienteeringSymmetry, FindsTheReversalOfAnInstanceSymmetricAboutTwoAxes) {
  const MirrorInstance in = mirrorInstance(2, 1, false, 250.0, 32, true);
  const std::vector<OrienteeringSymmetry> all = findSymmetries(in.reward, {in.length}, 0, in.end);
  ASSERT_EQ(all.size(), 3u) << "the mirror, the reversal and their product";
  for (const OrienteeringSymmetry& g : all) {
    EXPECT_EQ(g.reversed ? g.sigma[0] : g.sigma[in.end], g.reversed ? in.end : in.end);
    for (std::size_t i = 0; i < in.n; ++i) {
      EXPECT_EQ(g.sigma[g.sigma[i]], i);
      EXPECT_EQ(in.reward[g.sigma[i]], in.reward[i]);
      for (std::size_t j = 0; j < in.n; ++j) {
        const std::size_t a = g.reversed ? g.sigma[j] : g.sigma[i], b = g.reversed ? g.sigma[i] : g.sigma[j];
        EXPECT_EQ(in.length[a * in.n + b], in.length[i * in.n + j]);
      }
    }
  }
  // A cycle has no reversal to find (its start is its end); a plain mirror instance has no reversal.
  EXPECT_TRUE(findMirrorSymmetry(in.reward, {in.length}, 0, 0, true).empty());
  const MirrorInstance one_axis = mirrorInstance(4, 0, false, 250.0, 33);
  for (const OrienteeringSymmetry& g : findSymmetries(one_axis.reward, {one_axis.length}, 0, one_axis.end))
    EXPECT_FALSE(g.reversed) << "y = 50 is no axis of this one (random heights)";
}

TEST(OrienteeringSymmetry, OrbitalBranchingProvesTheHeldKarpOptimumWhateverTheFloor) {
  struct MirrorCase {
    std::size_t pairs, on_axis;
    bool cycle, both_axes;
    double budget;
    std::uint64_t seed;
  };
  // Mirrors (paths and cycles), and paths symmetric about two axes (quadruples of points: 13-14 points).
  constexpr MirrorCase kMirrorCases[] = {
      {6, 2, false, false, 200, 41}, {6, 1, true, false, 180, 42}, {5, 3, false, false, 230, 43},
      {7, 0, false, false, 210, 44}, {6, 2, true, false, 220, 45}, {5, 2, false, false, 170, 46},
      {3, 0, false, true, 220, 47},  {3, 0, false, true, 260, 48}, {2, 2, false, true, 240, 49}};
  int with_symmetry = 0, with_reversal = 0, branched = 0;
  for (const MirrorCase& c : kMirrorCases) {
    SCOPED_TRACE("seed " + std::to_string(c.seed));
    const MirrorInstance in = mirrorInstance(c.pairs, c.on_axis, c.cycle, c.budget, c.seed, c.both_axes);
    ASSERT_LE(in.n, 16u);
    const double optimum = test::heldKarpOptimum(in.length, in.reward, in.end, in.budget);
    ASSERT_GT(optimum, 0.0);
    const std::vector<OrienteeringSymmetry> symmetries = findSymmetries(in.reward, {in.length}, 0, in.end);
    ASSERT_FALSE(symmetries.empty());
    const auto round = [](double b) { return std::floor(b + 1e-6 * std::max(1.0, std::abs(b))); };
    OrienteeringLp::Query q;
    q.start = 0;
    q.open.assign(in.n, 1);
    q.capacity = {in.budget};
    for (const double floor :
         {optimum - 1.0, optimum - 5.0, -std::numeric_limits<double>::infinity(), optimum}) {
      SCOPED_TRACE("floor " + std::to_string(floor));
      OrienteeringLp lp(in.reward, {{in.length}}, in.end);
      OrienteeringBranchAndBound bnb(lp, symmetries);
      const OrienteeringBranchAndBound::Answer a = bnb.solve(q, floor, 100000, round);
      EXPECT_TRUE(a.complete);
      EXPECT_EQ(a.bound, std::max(optimum, floor)) << "the orbits lose no optimum";
      with_symmetry += a.symmetries > 0 ? 1 : 0;
      with_reversal += a.symmetries > 1 ? 1 : 0;
      branched += a.nodes > 1 ? 1 : 0;
    }
  }
  EXPECT_EQ(with_symmetry, 36) << "every root here is invariant";
  EXPECT_EQ(with_reversal, 12) << "the two-axes instances have three symmetries";
  EXPECT_GE(branched, 12) << "the cases must exercise the branching, not only the root";
}

}  // namespace pdm
