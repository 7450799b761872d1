// SPDX-License-Identifier: GPL-3.0-or-later
// What the simulator asks of every integrator (sim/integrator.h), held for CVODE and RODAS3 alike on
// systems with closed-form solutions: the state at the requested times, an event located where it
// crosses and not reported again, a restart from a new state, stability at the largest step on a stiff
// pair, steps counted across restarts, and invalid options refused.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim/cvode_integrator.h"
#include "sim/rosenbrock_integrator.h"
#include "support/test_ode_systems.h"

namespace pdm {
namespace {

using test::Decay;
using test::StiffPair;
using test::tightOptions;

template <class T>
class IntegratorContract : public ::testing::Test {};
using Integrators = ::testing::Types<CvodeIntegrator, RosenbrockIntegrator>;
TYPED_TEST_SUITE(IntegratorContract, Integrators);

TYPED_TEST(IntegratorContract, ExponentialDecayMatchesClosedForm) {
  Decay system(10.0, -1.0);  // the event never fires
  TypeParam integrator(system, tightOptions(1));
  const double y0 = 1.0;
  integrator.reset(0.0, &y0);
  for (int t = 5; t <= 60; t += 5) {
    const auto step = integrator.advance(t);
    ASSERT_EQ(step.status, Integrator::Status::ReachedTime);
    EXPECT_EQ(step.t, t);  // never beyond t_end
    EXPECT_NEAR(integrator.state()[0], std::exp(-t / 10.0), 1e-7 * std::exp(-t / 10.0)) << t;
  }
}

TYPED_TEST(IntegratorContract, LocatesRootAtKnownCrossing) {
  Decay system(10.0, 0.5);
  TypeParam integrator(system, tightOptions(1));
  const double y0 = 1.0;
  integrator.reset(0.0, &y0);
  const auto step = integrator.advance(100.0);
  ASSERT_EQ(step.status, Integrator::Status::Root);
  ASSERT_EQ(step.roots.size(), 1u);
  EXPECT_EQ(step.roots[0], -1);  // falling through the level
  const double t_cross = 10.0 * std::log(2.0);
  EXPECT_NEAR(step.t, t_cross, 1e-6 * t_cross);
  EXPECT_NEAR(integrator.state()[0], 0.5, 1e-6);
  // Continuing after the root reaches the requested time, and the crossing is not reported again.
  const auto rest = integrator.advance(20.0);
  EXPECT_EQ(rest.status, Integrator::Status::ReachedTime);
  EXPECT_NEAR(integrator.state()[0], std::exp(-2.0), 1e-7);
}

TYPED_TEST(IntegratorContract, ResetRestartsFromTheNewState) {
  Decay system(10.0, -1.0);
  TypeParam integrator(system, tightOptions(1));
  const double y0 = 1.0;
  integrator.reset(0.0, &y0);
  (void)integrator.advance(50.0);
  const double y1 = 2.0;
  integrator.reset(100.0, &y1);
  EXPECT_EQ(integrator.time(), 100.0);
  EXPECT_EQ(integrator.state()[0], 2.0);
  EXPECT_FALSE(integrator.stepped());
  const auto step = integrator.advance(110.0);
  ASSERT_EQ(step.status, Integrator::Status::ReachedTime);
  EXPECT_EQ(step.t, 110.0);
  EXPECT_TRUE(integrator.stepped());
  EXPECT_NEAR(integrator.state()[0], 2.0 * std::exp(-1.0), 1e-7);
}

TYPED_TEST(IntegratorContract, StiffLinearSystemStaysStableAtMaxStep5s) {
  StiffPair system;
  IntegratorOptions options = tightOptions(2);
  options.rtol = 1e-8;
  TypeParam integrator(system, options);
  test::expectStiffPairFollowsItsClosedForm(integrator);
  // The largest step is honoured: at least 3000 s / 5 s steps.
  EXPECT_GE(integrator.totalSteps(), 600);
}

TYPED_TEST(IntegratorContract, StepCounterGrowsAcrossAdvancesAndResets) {
  Decay system(10.0, -1.0);
  TypeParam integrator(system, tightOptions(1, 1.0));
  const double y0 = 1.0;
  integrator.reset(0.0, &y0);
  EXPECT_EQ(integrator.totalSteps(), 0);
  (void)integrator.advance(10.0);
  const long after_first = integrator.totalSteps();
  EXPECT_GE(after_first, 10);  // max step 1 s over 10 s
  (void)integrator.advance(20.0);
  const long after_second = integrator.totalSteps();
  EXPECT_GE(after_second, after_first + 10);
  integrator.reset(0.0, &y0);
  (void)integrator.advance(5.0);
  EXPECT_GE(integrator.totalSteps(), after_second + 5);
}

TYPED_TEST(IntegratorContract, RejectsInvalidOptions) {
  Decay system(1.0);
  IntegratorOptions bad;
  bad.max_step_s = 0.0;
  EXPECT_THROW(TypeParam(system, bad), std::invalid_argument);
  IntegratorOptions wrong_size;
  wrong_size.atol = {1e-8, 1e-8};
  EXPECT_THROW(TypeParam(system, wrong_size), std::invalid_argument);
}

}  // namespace
}  // namespace pdm
