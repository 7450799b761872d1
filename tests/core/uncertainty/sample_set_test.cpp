// SPDX-License-Identifier: GPL-3.0-or-later
// Common random numbers (docs/uncertainty.md section 3): sample i is a pure function of (seed, stream, i),
// the streams are disjoint, a source with sigma 0 draws nothing and changes no other draw, and with every
// sigma zero a sample is the deterministic problem exactly.
#include "uncertainty/sample_set.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "mission/route_evaluator.h"
#include "uncertainty/sample_problem.h"
#include "uncertainty_test_support.h"

namespace pdm {

TEST(SampleSet, SampleIIsTheSameWhateverTheSetSizeAndOrder) {
  const auto nominal = buildReplanningProblem(test::uncertainPaper10());
  const UncertaintySettings u = test::mildUncertainty();
  const SampleSet small(nominal, u, 7, SampleStream::Planning, 5);
  const SampleSet large(nominal, u, 7, SampleStream::Planning, 50);
  for (std::size_t i = 0; i < small.size(); ++i) EXPECT_EQ(small.draw(i), large.draw(i)) << i;
  const SampleDrawer drawer(*nominal, u);
  EXPECT_EQ(drawer.draw(7, SampleStream::Planning, 3), large.draw(3));
}

TEST(SampleSet, StreamsAndSeedsGiveDifferentDraws) {
  const auto nominal = buildReplanningProblem(test::uncertainPaper10());
  const SampleDrawer drawer(*nominal, test::mildUncertainty());
  const SampleDraw plan = drawer.draw(7, SampleStream::Planning, 0);
  EXPECT_NE(plan, drawer.draw(7, SampleStream::Evaluation, 0));
  EXPECT_NE(plan, drawer.draw(7, SampleStream::Truth, 0));
  EXPECT_NE(plan, drawer.draw(8, SampleStream::Planning, 0));
  EXPECT_NE(plan, drawer.draw(7, SampleStream::Planning, 1));
}

TEST(SampleSet, ASourceWithZeroSigmaDrawsNothingAndChangesNoOtherDraw) {
  const auto nominal = buildReplanningProblem(test::uncertainPaper10());
  UncertaintySettings u = test::mildUncertainty();
  const SampleDrawer with(*nominal, u);
  u.battery.capacity_rel_sigma = 0.0;
  const SampleDrawer without(*nominal, u);
  EXPECT_EQ(without.dimensions() + 1, with.dimensions());
  for (std::uint64_t i = 0; i < 20; ++i) {
    SampleDraw a = with.draw(3, SampleStream::Planning, i);
    const SampleDraw b = without.draw(3, SampleStream::Planning, i);
    EXPECT_EQ(b.capacity_scale, 1.0);
    a.capacity_scale = 1.0;
    EXPECT_EQ(a, b) << i;
  }
}

TEST(SampleSet, DrawsStayInTheirPhysicalRanges) {
  UncertaintySettings u = test::mildUncertainty();
  u.fault.efficiency_sigma = 0.5;  // wide: most raw draws fall outside (0, 0.85]
  u.initial_state.soc_sigma = 0.5;
  u.battery.capacity_rel_sigma = 0.8;
  const auto nominal = buildReplanningProblem(test::uncertainPaper10(u));
  const double soc0 = nominal->model->battery().soc(nominal->start.battery.q_b);
  const SampleSet set(nominal, u, 1, SampleStream::Planning, 300);
  for (std::size_t i = 0; i < set.size(); ++i) {
    const SampleDraw& d = set.draw(i);
    EXPECT_GT(d.fault_efficiency[0], 0.0);
    EXPECT_LE(d.fault_efficiency[0], 0.85);
    EXPECT_GT(soc0 + d.soc_offset, 0.0);
    EXPECT_LE(soc0 + d.soc_offset, 1.0);
    EXPECT_GT(d.capacity_scale, 0.0);
    EXPECT_GE(d.wind.speed_mps, 0.0);
    const double soc = set.problem(i)->model->battery().soc(set.problem(i)->start.battery.q_b);
    EXPECT_GT(soc, 0.0);
    EXPECT_LE(soc, 1.0 + 1e-12);
  }
}

TEST(SampleSet, WithEverySigmaZeroASampleFliesExactlyAsTheDeterministicProblem) {
  const auto nominal = buildReplanningProblem(test::uncertainPaper10(UncertaintySettings{}));
  const SampleSet set(nominal, UncertaintySettings{}, 5, SampleStream::Planning, 3);
  const std::vector<int> route{4, 8, 9, 7, 1};
  RouteEvaluator det(nominal);
  const Evaluation d = det.evaluate(route);
  for (std::size_t i = 0; i < set.size(); ++i) {
    RouteEvaluator ev(set.problem(i));
    const Evaluation e = ev.evaluate(route);
    EXPECT_EQ(e.feasible, d.feasible);
    EXPECT_EQ(e.end->t_s, d.end->t_s);  // bit for bit
    EXPECT_EQ(e.end->battery.q_b, d.end->battery.q_b);
    EXPECT_EQ(e.end->motor1_temp_k, d.end->motor1_temp_k);
    EXPECT_EQ(e.end->x_m, d.end->x_m);
    EXPECT_EQ(e.margin, d.margin);
  }
}

TEST(SampleSet, GustsAreAStationaryOrnsteinUhlenbeckProcess) {
  UncertaintySettings u;
  u.wind.gust_sigma_mps = 2.0;
  u.wind.gust_time_constant_s = 20.0;
  const auto path = makeDisturbancePath(u, 100.0, 3, SampleStream::Planning, 0);
  ASSERT_TRUE(path && path->hasGusts() && !path->hasNoise());
  // n = 40000 cells of an AR(1) with a = exp(-1/20) = 0.951: the sd estimate's relative error is about
  // sqrt((1 + a^2) / (2 n (1 - a^2))) = 0.0158, so 4 of those is a 6.5 % tolerance.
  const std::size_t n = 40000;
  double sum2 = 0.0, lag = 0.0;
  DisturbanceCell prev = path->cell(0);
  for (std::size_t k = 0; k < n; ++k) {
    const DisturbanceCell c = path->cell(k);
    sum2 += c.gust.east_mps * c.gust.east_mps;
    if (k > 0) lag += c.gust.east_mps * prev.gust.east_mps;
    prev = c;
  }
  const double sd = std::sqrt(sum2 / n);
  EXPECT_NEAR(sd, 2.0, 2.0 * 0.065);
  // The lag-1 autocorrelation estimate of an AR(1) has standard error sqrt((1 - a^2) / n) = 0.0015
  // (Bartlett); 0.01 is over 6 of those.
  EXPECT_NEAR(lag / sum2, std::exp(-1.0 / 20.0), 0.01);
  // Indexed by mission time from the origin.
  EXPECT_EQ(path->cellIndex(100.0), 0u);
  EXPECT_EQ(path->cellIndex(101.5), 1u);
}

TEST(SampleSet, TheLargestGustIsTheLargestOverTheCellsAskedForInAnyOrderOfAsking) {
  UncertaintySettings u;
  u.wind.gust_sigma_mps = 2.0;
  u.wind.gust_time_constant_s = 20.0;
  const auto path = makeDisturbancePath(u, 0.0, 5, SampleStream::Planning, 1);
  ASSERT_TRUE(path && path->hasGusts());
  const auto scanned = [&](std::size_t cells) {
    double m = 0.0;
    for (std::size_t k = 0; k < cells; ++k) m = std::max(m, path->cell(k).gust.speed());
    return m;
  };
  // Longer, shorter, the same and longer again: maxGust keeps its largest answer and must not hand it to a
  // shorter horizon (the first 50 cells' largest gust is below the first 5000's for this seed).
  ASSERT_LT(scanned(50), scanned(5000));
  for (std::size_t cells : {std::size_t{700}, std::size_t{5000}, std::size_t{50}, std::size_t{5000},
                            std::size_t{7200}, std::size_t{1}})
    EXPECT_EQ(path->maxGust(cells), scanned(cells)) << cells;
  EXPECT_EQ(path->maxGust(0), 0.0);
}

}  // namespace pdm
