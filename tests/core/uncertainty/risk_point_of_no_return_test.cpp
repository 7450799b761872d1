// SPDX-License-Identifier: GPL-3.0-or-later
// The point of no return at a risk level (issue 14 under uncertainty): with every sigma zero it is the
// deterministic point; a smaller risk never gives a later point (the quantile of the same samples); the
// samples' own points bracket it as the definition says; the result does not depend on the thread count.
#include <gtest/gtest.h>

#include <algorithm>

#include "mission/route_no_return.h"
#include "uncertainty/risk_point_of_no_return.h"
#include "uncertainty/sample_drawer.h"
#include "uncertainty/sample_set.h"
#include "uncertainty_test_support.h"

namespace pdm {
namespace {

// paper-10's route that loses its return 16 s before it overheats (docs/station.md): 445.6 s in calm air.
const std::vector<int> kNoReturnRoute = {3, 7, 9, 10, 1};
constexpr int kSamples = 20;  // each sample is a full search (~70 direct returns): few, the checks are exact

double timeOf(const PointOfNoReturn& p) {
  return p.kind == PointOfNoReturn::Kind::At ? p.t_s : (p.kind == PointOfNoReturn::Kind::Always ? 1e9 : -1e9);
}

TEST(RiskPointOfNoReturn, WithoutUncertaintyItIsTheDeterministicPoint) {
  const auto problem = buildReplanningProblem(test::uncertainPaper10(UncertaintySettings{}, 0.0));
  RiskNoReturnOptions o;
  o.samples = 3;
  const PointOfNoReturn at_risk = pointOfNoReturnAtRisk(problem, UncertaintySettings{}, kNoReturnRoute, o);
  const PointOfNoReturn nominal = pointOfNoReturnAfterFault(*problem, kNoReturnRoute);
  ASSERT_EQ(nominal.kind, PointOfNoReturn::Kind::At);
  EXPECT_EQ(at_risk.kind, nominal.kind);
  EXPECT_DOUBLE_EQ(at_risk.t_s, nominal.t_s);
  EXPECT_NEAR(at_risk.x_m, nominal.x_m, 1e-6);
  EXPECT_NEAR(at_risk.y_m, nominal.y_m, 1e-6);
}

TEST(RiskPointOfNoReturn, IsTheQuantileOfTheSamplesPoints) {
  const Scenario s = test::uncertainPaper10();
  const auto problem = buildReplanningProblem(s);
  const UncertaintySettings& u = *s.uncertainty;
  RiskNoReturnOptions o;
  o.samples = kSamples;
  o.threads = 2;
  o.risk = 0.1;  // 2 of 20 samples may have lost their return by then
  const PointOfNoReturn p = pointOfNoReturnAtRisk(problem, u, kNoReturnRoute, o);

  // Each sample's own point, one by one on this thread.
  const SampleDrawer drawer(*problem, u);
  std::vector<double> t;
  for (int i = 0; i < kSamples; ++i)
    t.push_back(timeOf(pointOfNoReturnAfterFault(
        *SampleSet::makeSample(*problem, drawer, u, o.seed, SampleStream::Planning, static_cast<std::uint64_t>(i)),
        kNoReturnRoute)));
  const auto later = std::count_if(t.begin(), t.end(), [&](double ti) { return ti >= timeOf(p); });
  const auto strictly = std::count_if(t.begin(), t.end(), [&](double ti) { return ti > timeOf(p); });
  const int allowed = UncertaintySettings::allowedFailures(o.risk, kSamples);
  EXPECT_GE(later, kSamples - allowed);     // a return started then gets home on enough samples
  EXPECT_LT(strictly, kSamples - allowed);  // and no later time would do

  RiskNoReturnOptions one = o;
  one.threads = 1;
  const PointOfNoReturn q = pointOfNoReturnAtRisk(problem, u, kNoReturnRoute, one);
  EXPECT_EQ(q.kind, p.kind);
  EXPECT_EQ(q.t_s, p.t_s);
  EXPECT_EQ(q.direct_returns, p.direct_returns);

  RiskNoReturnOptions strict = o;
  strict.risk = 0.01;  // none may have lost it
  EXPECT_LE(timeOf(pointOfNoReturnAtRisk(problem, u, kNoReturnRoute, strict)), timeOf(p));
}

}  // namespace
}  // namespace pdm
