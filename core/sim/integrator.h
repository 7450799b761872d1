// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the simulator asks of an ODE integrator (docs/simulator.md#numerics): restart from a state, integrate
// to a time or by one internal step, stop at the first zero crossing of the system's event functions, and
// give the state anywhere within the last step. Two implementations: CVODE's BDF (the reference, used by
// every recorded flight) and a Rosenbrock method on small systems (the planning samples).
#include <vector>

#include "sim/ode_system.h"

namespace pdm {

struct IntegratorOptions {
  double rtol = 1e-6;
  std::vector<double> atol;  // one per state component; empty = 1e-8 for all
  double max_step_s = 5.0;
  long max_steps = 200000;  // per advance() call

  [[nodiscard]] bool valid() const { return rtol > 0 && max_step_s > 0 && max_steps > 0; }
};

class Integrator {
 public:
  enum class Status { ReachedTime, Root, Error };
  struct Advance {
    Status status = Status::Error;
    double t = 0.0;
    std::vector<int> roots;  // for Status::Root: +1 / -1 per event function that crossed, 0 otherwise
  };
  struct Stats {
    long steps = 0, rhs_evals = 0, newton_iters = 0, jacobian_evals = 0, error_test_fails = 0, root_evals = 0;
  };

  virtual ~Integrator() = default;

  // Restarts from (t0, y0): the system's right-hand side may have changed discontinuously. A positive
  // `first_step_s` replaces the integrator's own estimate of the first step (0: let it estimate it).
  virtual void reset(double t0, const double* y0, double first_step_s = 0.0) = 0;
  // Integrates to t_end (never beyond), stopping early at an event.
  Advance advance(double t_end) { return advance(t_end, t_end); }
  // Returns the state at t_out <= t_stop, interpolated within the last step: the integrator may step
  // beyond t_out (never beyond t_stop) and goes on from there at the next call, so sampling the state at
  // t_out costs no restart and no step of its own. Stops early at an event.
  virtual Advance advance(double t_out, double t_stop) = 0;
  // One internal step of the integrator's own choosing, never beyond t_stop: returns at the step's end, at
  // t_stop, or at an event within the step (events are located over the whole step, not split at any t_out).
  virtual Advance step(double t_stop) = 0;
  // The state at t within the last step (the step's interpolant, as advance() returns it at a t_out).
  virtual void interpolate(double t, double* y) const = 0;

  // Counters since construction, summed across resets.
  [[nodiscard]] virtual const Stats& stats() const = 0;
  [[nodiscard]] virtual const double* state() const = 0;
  [[nodiscard]] virtual double time() const = 0;
  // Whether a call since the last reset has stepped (CVODE bounds its first step by the first call's t_out).
  [[nodiscard]] virtual bool stepped() const = 0;
  [[nodiscard]] long totalSteps() const { return stats().steps; }
  [[nodiscard]] virtual int size() const = 0;
};

}  // namespace pdm
