// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// RAII wrapper around SUNDIALS CVODE (BDF, dense Newton) — the only file that includes SUNDIALS.
// One integrator per OdeSystem, reused across segments with reset(); not thread-safe (one per thread).
// The largest internal step is the simulation's dt (the paper's 5 s); event functions of the system are
// located by CVODE's root finding.
#include <memory>
#include <vector>

#include "sim/integrator.h"

namespace pdm {

class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(OdeSystem& system, const IntegratorOptions& options);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void reset(double t0, const double* y0, double first_step_s = 0.0) override;
  using Integrator::advance;
  Advance advance(double t_out, double t_stop) override;
  Advance step(double t_stop) override;
  void interpolate(double t, double* y) const override;

  [[nodiscard]] const Stats& stats() const override { return totals_; }
  [[nodiscard]] const double* state() const override;
  [[nodiscard]] double time() const override { return t_; }
  [[nodiscard]] bool stepped() const override { return stepped_; }
  [[nodiscard]] int size() const override { return n_; }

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
