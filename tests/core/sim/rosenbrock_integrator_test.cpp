// SPDX-License-Identifier: GPL-3.0-or-later
// The RODAS3 integrator (sim/rosenbrock_integrator.h) beyond the contract it shares with CVODE
// (integrator_contract_test.cpp): its order measured on fixed steps, stability far beyond the fast time
// constant, and the interpolant and the one-step calls the simulator relies on.
#include "sim/rosenbrock_integrator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_ode_systems.h"

namespace pdm {
namespace {

using test::Decay;
using test::StiffPair;
using test::tightOptions;

// dy/dt = -2 t y^2, y(0) = 1: y = 1 / (1 + t^2), nonlinear and non-autonomous (the method's df/dt term).
class Rational final : public OdeSystem {
 public:
  [[nodiscard]] int size() const override { return 1; }
  void derivatives(double t, const double* y, double* ydot) override { ydot[0] = -2.0 * t * y[0] * y[0]; }
};

// A forced oscillator: y0' = y1, y1' = -y0 + cos(2 t), y(0) = (0, 0): y0 = (cos t - cos 2t) / 3.
class Forced final : public OdeSystem {
 public:
  [[nodiscard]] int size() const override { return 2; }
  void derivatives(double t, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = -y[0] + std::cos(2.0 * t);
  }
};

// The error at t_end with the step held at h (tolerances so loose that only the largest step limits it).
template <class System>
double fixedStepError(System& system, const double* y0, double t_end, double h, double exact) {
  IntegratorOptions o;
  o.rtol = 1e6;
  o.atol.assign(static_cast<std::size_t>(system.size()), 1e6);
  o.max_step_s = h;
  RosenbrockIntegrator integrator(system, o);
  integrator.reset(0.0, y0, h);
  const auto end = integrator.advance(t_end);
  EXPECT_EQ(end.status, Integrator::Status::ReachedTime);
  return std::abs(integrator.state()[0] - exact);
}

TEST(RosenbrockIntegrator, IsOfThirdOrderOnFixedSteps) {
  // Halving the step divides a third-order method's global error by 8: log2 of the ratio is 3 up to the
  // next term of the error's expansion, a few tenths at these steps.
  Rational rational;
  const double one = 1.0;
  const double exact_rational = 1.0 / (1.0 + 4.0);
  Forced forced;
  const double zero[2] = {0.0, 0.0};
  const double exact_forced = (std::cos(3.0) - std::cos(6.0)) / 3.0;
  for (const double h : {0.1, 0.05}) {
    const double order_rational = std::log2(fixedStepError(rational, &one, 2.0, h, exact_rational) /
                                            fixedStepError(rational, &one, 2.0, h / 2.0, exact_rational));
    const double order_forced = std::log2(fixedStepError(forced, zero, 3.0, h, exact_forced) /
                                          fixedStepError(forced, zero, 3.0, h / 2.0, exact_forced));
    EXPECT_NEAR(order_rational, 3.0, 0.3) << h;
    EXPECT_NEAR(order_forced, 3.0, 0.3) << h;
  }
}

TEST(RosenbrockIntegrator, StiffLinearSystemStaysStableFarBeyondTheFastTimeConstant) {
  // L-stable: at steps of 20 s (20 times the fast time constant) the fast mode is damped, not amplified.
  StiffPair system;
  IntegratorOptions options = tightOptions(2, 20.0);
  options.rtol = 1e-8;
  RosenbrockIntegrator integrator(system, options);
  test::expectStiffPairFollowsItsClosedForm(integrator);
  EXPECT_GE(integrator.totalSteps(), 150);  // the largest step is honoured: 3000 s / 20 s
}

TEST(RosenbrockIntegrator, StepsOnItsOwnAndInterpolatesWithinTheStep) {
  Decay system(10.0, -1.0);
  IntegratorOptions options = tightOptions(1, 5.0);
  options.rtol = 1e-6;
  options.atol = {1e-9};
  RosenbrockIntegrator integrator(system, options);
  const double y0 = 1.0;
  integrator.reset(0.0, &y0);
  // advance(t_out, t_stop) returns at t_out and may have stepped beyond it, never beyond t_stop.
  const auto first = integrator.advance(0.001, 30.0);
  ASSERT_EQ(first.status, Integrator::Status::ReachedTime);
  EXPECT_EQ(first.t, 0.001);
  EXPECT_NEAR(integrator.state()[0], std::exp(-0.0001), 1e-8);
  double t = first.t;
  while (t < 30.0) {
    const auto step = integrator.step(30.0);
    ASSERT_EQ(step.status, Integrator::Status::ReachedTime);
    ASSERT_GT(step.t, t);
    ASSERT_LE(step.t, 30.0);
    EXPECT_NEAR(integrator.state()[0], std::exp(-step.t / 10.0), 1e-5 * std::exp(-step.t / 10.0)) << step.t;
    // Within the step just taken the interpolant holds the same accuracy.
    double mid = 0.0;
    integrator.interpolate(0.5 * (t + step.t), &mid);
    EXPECT_NEAR(mid, std::exp(-0.5 * (t + step.t) / 10.0), 1e-5) << step.t;
    t = step.t;
  }
  EXPECT_EQ(t, 30.0);
}

}  // namespace
}  // namespace pdm
