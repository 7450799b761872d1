// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// RAII wrapper around SUNDIALS CVODE (BDF, dense Newton) — the only file that includes SUNDIALS.
// One integrator per OdeSystem, reused across segments with reset(); not thread-safe (one per thread).
// The largest internal step is the simulation's dt (the paper's 5 s); event functions of the system are
// located by CVODE's root finding.
#include <memory>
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

class CvodeIntegrator {
 public:
  enum class Status { ReachedTime, Root, Error };
  struct Advance {
    Status status = Status::Error;
    double t = 0.0;
    std::vector<int> roots;  // for Status::Root: +1 / -1 per event function that crossed, 0 otherwise
  };

  CvodeIntegrator(OdeSystem& system, const IntegratorOptions& options);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Restarts from (t0, y0): the system's right-hand side may have changed discontinuously. A positive
  // `first_step_s` replaces CVODE's own estimate of the first step (0: let CVODE estimate it).
  void reset(double t0, const double* y0, double first_step_s = 0.0);
  // Integrates to t_end (never beyond), stopping early at an event.
  Advance advance(double t_end) { return advance(t_end, t_end); }
  // Returns the state at t_out <= t_stop, interpolated within CVODE's last step: the integrator may step
  // beyond t_out (never beyond t_stop) and goes on from there at the next call, so sampling the state at
  // t_out costs no restart and no step of its own. Stops early at an event.
  Advance advance(double t_out, double t_stop);
  // One internal step of CVODE's own choosing, never beyond t_stop: returns at the step's end, at t_stop,
  // or at an event within the step (events are located over the whole step, not split at any t_out).
  Advance step(double t_stop);
  // The state at t within the last step (the step's interpolant, as advance() returns it at a t_out).
  void interpolate(double t, double* y) const;

  struct Stats {
    long steps = 0, rhs_evals = 0, newton_iters = 0, jacobian_evals = 0, error_test_fails = 0, root_evals = 0;
  };
  // Counters since construction, summed across resets.
  [[nodiscard]] const Stats& stats() const { return totals_; }

  [[nodiscard]] const double* state() const;
  [[nodiscard]] double time() const { return t_; }
  // Whether a call since the last reset has stepped: CVODE bounds its first step by the first call's t_out.
  [[nodiscard]] bool stepped() const { return stepped_; }
  [[nodiscard]] long totalSteps() const { return totals_.steps; }
  [[nodiscard]] int size() const { return n_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  OdeSystem& system_;
  int n_ = 0;
  double t_ = 0.0;
  bool stepped_ = false;
  Stats readCounters() const;
  Advance run(double t_end, double t_stop, int task);
  Stats totals_;
  Stats since_reset_;  // counters already added to totals_ since the last reset
};

}  // namespace pdm
