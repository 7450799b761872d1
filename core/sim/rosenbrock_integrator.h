// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A one-step stiff integrator for small systems: the Rosenbrock method RODAS3 (Sandu et al. 1997; Hairer and
// Wanner, Solving ODEs II, section IV.7): four stages, order 3 with an embedded order 2, L-stable and stiffly
// accurate, so the battery's fast RC pair is damped at any step. Its Jacobian is taken by differences at
// every step. The state within a step is the cubic Hermite interpolant of its ends; events are located on it.
// Why not CVODE here: on the simulator's six states CVODE's work per step (its vector table, the Nordsieck
// history, the order selection) costs several times the right-hand side, and after each restart at a
// segment boundary it climbs back from order 1 (docs/simulator.md#numerics). Not thread-safe (one per
// thread).
#include <Eigen/Core>

#include "sim/integrator.h"

namespace pdm {

class RosenbrockIntegrator final : public Integrator {
 public:
  static constexpr int kMaxStates = 8;

  RosenbrockIntegrator(OdeSystem& system, const IntegratorOptions& options);

  void reset(double t0, const double* y0, double first_step_s = 0.0) override;
  using Integrator::advance;
  Advance advance(double t_out, double t_stop) override;
  Advance step(double t_stop) override;
  void interpolate(double t, double* y) const override;

  [[nodiscard]] const Stats& stats() const override { return stats_; }
  [[nodiscard]] const double* state() const override { return y_.data(); }
  [[nodiscard]] double time() const override { return t_; }
  [[nodiscard]] bool stepped() const override { return stepped_; }
  [[nodiscard]] int size() const override { return n_; }

 private:
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxStates>;
  using Roots = Eigen::Matrix<double, Eigen::Dynamic, 1>;

  void rhs(double t, const Vec& y, Vec& f);
  void events(double t, const Vec& y, Roots& g);
  // One accepted step from the end of the last one, never beyond t_stop (rejected tries repeat inside).
  bool takeStep(double t_stop);
  // The first crossing of an event in (t_, t_hi] (t_hi within the last step, g_hi its events), if any:
  // returns there as Status::Root. Otherwise moves the return point to t_hi.
  bool crossingBefore(double t_hi, const Roots& g_hi, Advance& out);
  // The earliest crossing in (t_lo, t_hi] of an event whose sign differs between g_lo and g_hi, on the
  // interpolant: its time, with +1 / -1 in `roots` for each event that crossed there.
  double locate(double t_lo, Roots g_lo, double t_hi, Roots g_hi, std::vector<int>& roots);
  // Factors I / (h gamma) - J into lu_; false when it is singular.
  bool factor(double h);
  // b := (I / (h gamma) - J)^-1 b with the last factorisation.
  void solve(Vec& b) const;
  [[nodiscard]] double weightedNorm(const Vec& e, const Vec& y0, const Vec& y1) const;
  [[nodiscard]] double firstStep(double t_stop);

  OdeSystem& system_;
  IntegratorOptions options_;
  int n_ = 0;
  int m_ = 0;  // event functions
  Vec atol_;
  // The last step [t0_, t1_] with its ends' states and derivatives (the interpolant).
  double t0_ = 0.0, t1_ = 0.0;
  Vec y0_, f0_, y1_, f1_;
  Roots g1_;  // the events at t1_
  // The point of the last return (t_ within the last step), its state and events.
  double t_ = 0.0;
  Vec y_;
  Roots g_;
  double h_ = 0.0;         // the next step's size (0: estimate it)
  bool rejected_ = false;  // the last try was rejected: the next step may not grow
  bool stepped_ = false;
  Stats stats_;
  // Scratch of one step (members so that a step allocates nothing).
  Mat jacobian_;
  // I / (h gamma) - J factored with partial pivoting, row-major (on at most 8 states a plain loop is several
  // times cheaper than Eigen's dynamic-size LU and its triangular solves).
  double lu_[kMaxStates * kMaxStates] = {};
  int pivot_[kMaxStates] = {};
  double inverse_diagonal_[kMaxStates] = {};  // of U: the back substitution multiplies (a division's latency)
  Vec dfdt_, k1_, k2_, k3_, k4_, stage_, fs_, yn_;
  Roots g_mid_;
};

}  // namespace pdm
