// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small ODE systems with closed-form solutions, shared by the integrators' tests.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/integrator.h"

namespace pdm::test {

// dy/dt = -y / tau, y(0) = y0: y = y0 exp(-t / tau); event y - level crosses at tau ln(y0 / level).
class Decay final : public OdeSystem {
 public:
  explicit Decay(double tau_s, double level = 0.5) : tau_s_(tau_s), level_(level) {}
  [[nodiscard]] int size() const override { return 1; }
  void derivatives(double, const double* y, double* ydot) override { ydot[0] = -y[0] / tau_s_; }
  [[nodiscard]] int rootCount() const override { return 1; }
  void roots(double, const double* y, double* g) override { g[0] = y[0] - level_; }

 private:
  double tau_s_;
  double level_;
};

// Two modes with time constants 1 s and 1000 s, mixed: u = (y0 + y1) / 2 decays fast, w = (y0 - y1) / 2
// slowly, so y0 = u + w and y1 = u - w. A 5 s step is 5x the fast time constant: explicit methods blow up.
class StiffPair final : public OdeSystem {
 public:
  [[nodiscard]] int size() const override { return 2; }
  void derivatives(double, const double* y, double* ydot) override {
    const double u = 0.5 * (y[0] + y[1]);
    const double w = 0.5 * (y[0] - y[1]);
    const double du = -u / 1.0;
    const double dw = -w / 1000.0;
    ydot[0] = du + dw;
    ydot[1] = du - dw;
  }
};

inline IntegratorOptions tightOptions(int n, double max_step_s = 5.0) {
  IntegratorOptions o;
  o.rtol = 1e-9;
  o.atol.assign(n, 1e-12);
  o.max_step_s = max_step_s;
  return o;
}

// Integrates the stiff pair from (3, -1) (u0 = 1, w0 = 2) to 3000 s, checking the closed form every 100 s:
// an integrator that amplified the fast mode at its largest step would leave it.
inline void expectStiffPairFollowsItsClosedForm(Integrator& integrator) {
  const double y0[2] = {3.0, -1.0};
  integrator.reset(0.0, y0);
  for (double t = 100.0; t <= 3000.0; t += 100.0) {
    const auto step = integrator.advance(t);
    ASSERT_EQ(step.status, Integrator::Status::ReachedTime) << t;
    const double u = std::exp(-t);
    const double w = 2.0 * std::exp(-t / 1000.0);
    EXPECT_NEAR(integrator.state()[0], u + w, 1e-6) << t;
    EXPECT_NEAR(integrator.state()[1], u - w, 1e-6) << t;
  }
}

}  // namespace pdm::test
