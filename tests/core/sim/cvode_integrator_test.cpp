// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/cvode_integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/test_ode_systems.h"

namespace pdm {
namespace {

using test::Decay;
using test::StiffPair;
using test::tightOptions;

TEST(CvodeIntegrator, ExponentialDecayMatchesClosedForm) {
  Decay system(10.0, -1.0);  // the event never fires
  CvodeIntegrator integrator(system, tightOptions(1));
  const double y0 = 1.0;
  integrator.reset(0.0, &y0);
  for (int t = 5; t <= 60; t += 5) {
    const auto step = integrator.advance(t);
    ASSERT_EQ(step.status, CvodeIntegrator::Status::ReachedTime);
    EXPECT_EQ(step.t, t);  // never beyond t_end
    EXPECT_NEAR(integrator.state()[0], std::exp(-t / 10.0), 1e-7 * std::exp(-t / 10.0)) << t;
  }
}

TEST(CvodeIntegrator, LocatesRootAtKnownCrossing) {
  Decay system(10.0, 0.5);
  CvodeIntegrator integrator(system, tightOptions(1));
  const double y0 = 1.0;
  integrator.reset(0.0, &y0);
  const auto step = integrator.advance(100.0);
  ASSERT_EQ(step.status, CvodeIntegrator::Status::Root);
  ASSERT_EQ(step.roots.size(), 1u);
  EXPECT_EQ(step.roots[0], -1);  // falling through the level
  const double t_cross = 10.0 * std::log(2.0);
  EXPECT_NEAR(step.t, t_cross, 1e-6 * t_cross);
  EXPECT_NEAR(integrator.state()[0], 0.5, 1e-6);
  // Continuing after the root reaches the requested time.
  const auto rest = integrator.advance(20.0);
  EXPECT_EQ(rest.status, CvodeIntegrator::Status::ReachedTime);
  EXPECT_NEAR(integrator.state()[0], std::exp(-2.0), 1e-7);
}

TEST(CvodeIntegrator, ResetRestartsFromTheNewState) {
  Decay system(10.0, -1.0);
  CvodeIntegrator integrator(system, tightOptions(1));
  const double y0 = 1.0;
  integrator.reset(0.0, &y0);
  (void)integrator.advance(50.0);
  const double y1 = 2.0;
  integrator.reset(100.0, &y1);
  EXPECT_EQ(integrator.time(), 100.0);
  EXPECT_EQ(integrator.state()[0], 2.0);
  const auto step = integrator.advance(110.0);
  ASSERT_EQ(step.status, CvodeIntegrator::Status::ReachedTime);
  EXPECT_EQ(step.t, 110.0);
  EXPECT_NEAR(integrator.state()[0], 2.0 * std::exp(-1.0), 1e-7);
}

TEST(CvodeIntegrator, StiffLinearSystemStaysStableAtMaxStep5s) {
  StiffPair system;
  IntegratorOptions options = tightOptions(2);
  options.rtol = 1e-8;
  CvodeIntegrator integrator(system, options);
  const double y0[2] = {3.0, -1.0};  // u0 = 1, w0 = 2
  integrator.reset(0.0, y0);
  for (double t = 100.0; t <= 3000.0; t += 100.0) {
    const auto step = integrator.advance(t);
    ASSERT_EQ(step.status, CvodeIntegrator::Status::ReachedTime) << t;
    const double u = std::exp(-t);
    const double w = 2.0 * std::exp(-t / 1000.0);
    EXPECT_NEAR(integrator.state()[0], u + w, 1e-6) << t;
    EXPECT_NEAR(integrator.state()[1], u - w, 1e-6) << t;
  }
  // The largest step is honoured: at least 3000 s / 5 s steps.
  EXPECT_GE(integrator.totalSteps(), 600);
}

TEST(CvodeIntegrator, StepCounterGrowsAcrossAdvancesAndResets) {
  Decay system(10.0, -1.0);
  CvodeIntegrator integrator(system, tightOptions(1, 1.0));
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

TEST(CvodeIntegrator, RejectsInvalidOptions) {
  Decay system(1.0);
  IntegratorOptions bad;
  bad.max_step_s = 0.0;
  EXPECT_THROW(CvodeIntegrator(system, bad), std::invalid_argument);
  IntegratorOptions wrong_size;
  wrong_size.atol = {1e-8, 1e-8};
  EXPECT_THROW(CvodeIntegrator(system, wrong_size), std::invalid_argument);
}

}  // namespace
}  // namespace pdm
