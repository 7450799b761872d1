// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The continuous dynamics handed to the integrator: dy/dt = f(t, y) and event functions g(t, y) whose
// zero crossings stop the integration. Implementations are owned by their caller; the integrator only
// borrows them and calls them from the thread that runs it.

namespace pdm {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  [[nodiscard]] virtual int size() const = 0;
  virtual void derivatives(double t, const double* y, double* ydot) = 0;
  [[nodiscard]] virtual int rootCount() const { return 0; }
  virtual void roots(double /*t*/, const double* /*y*/, double* /*g*/) {}
};

}  // namespace pdm
