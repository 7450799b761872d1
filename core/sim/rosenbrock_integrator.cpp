// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/rosenbrock_integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pdm/error.h"

namespace pdm {
namespace {

// RODAS3 in the form of Hairer and Wanner's codes: stage i solves (I/(h gamma) - J) k_i = f(t + alpha_i h,
// y + sum_j a_ij k_j) + sum_j (c_ij / h) k_j + h gamma_i df/dt; the step is y + sum_j m_j k_j, and its error
// the last stage (stiffly accurate: the solution is the last stage's point plus k_4).
constexpr double kGamma = 0.5;
constexpr double kGammaTime[4] = {0.5, 1.5, 0.0, 0.0};
constexpr double kC21 = 4.0, kC31 = 1.0, kC32 = -1.0, kC41 = 1.0, kC42 = -1.0, kC43 = -8.0 / 3.0;
// a_31 = a_41 = 2, a_43 = 1 (the others 0); alpha = (0, 0, 1, 1); m = (2, 0, 1, 1).
constexpr double kErrorOrder = 3.0;  // the embedded pair's local error is O(h^3): steps grow by err^(-1/3)
constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 6.0;
const double kSqrtEps = std::sqrt(std::numeric_limits<double>::epsilon());

bool crossed(double lo, double hi) {
  return (lo < 0.0) != (hi < 0.0);
}

}  // namespace

RosenbrockIntegrator::RosenbrockIntegrator(OdeSystem& system, const IntegratorOptions& options)
    : system_(system), options_(options), n_(system.size()), m_(system.rootCount()) {
  if (!options.valid())
    throw ConfigurationError("RosenbrockIntegrator: invalid options", "IntegratorOptions");
  if (n_ < 1 || n_ > kMaxStates)
    throw ConfigurationError("RosenbrockIntegrator: at most 8 states", "IntegratorOptions");
  if (!options.atol.empty() && static_cast<int>(options.atol.size()) != n_)
    throw ConfigurationError("RosenbrockIntegrator: atol needs one value per state",
                             "IntegratorOptions.atol");
  atol_.resize(n_);
  for (int i = 0; i < n_; ++i)
    atol_[i] = options.atol.empty() ? 1e-8 : options.atol[static_cast<std::size_t>(i)];
  for (Vec* v : {&y0_, &f0_, &y1_, &f1_, &y_, &dfdt_, &k1_, &k2_, &k3_, &k4_, &stage_, &fs_, &yn_})
    v->setZero(n_);
  jacobian_.setZero(n_, n_);
  g1_.setZero(m_);
  g_.setZero(m_);
  g_mid_.setZero(m_);
}

void RosenbrockIntegrator::rhs(double t, const Vec& y, Vec& f) {
  system_.derivatives(t, y.data(), f.data());
  ++stats_.rhs_evals;
}

void RosenbrockIntegrator::events(double t, const Vec& y, Roots& g) {
  if (m_ == 0) return;
  system_.roots(t, y.data(), g.data());
  ++stats_.root_evals;
}

void RosenbrockIntegrator::reset(double t0, const double* y0, double first_step_s) {
  for (int i = 0; i < n_; ++i) y1_[i] = y0[i];
  t0_ = t1_ = t_ = t0;
  rhs(t0, y1_, f1_);
  events(t0, y1_, g1_);
  y0_ = y1_;
  f0_ = f1_;
  y_ = y1_;
  g_ = g1_;
  h_ = first_step_s > 0.0 ? first_step_s : 0.0;
  rejected_ = false;
  stepped_ = false;
}

double RosenbrockIntegrator::weightedNorm(const Vec& e, const Vec& y0, const Vec& y1) const {
  double sum = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double w = atol_[i] + options_.rtol * std::max(std::abs(y0[i]), std::abs(y1[i]));
    sum += (e[i] / w) * (e[i] / w);
  }
  return std::sqrt(sum / n_);
}

double RosenbrockIntegrator::firstStep(double t_stop) {
  // Hairer, Norsett and Wanner's estimate (Solving ODEs I, II.4), on the derivative and its change along
  // an explicit Euler probe; the probe sees the stiff components, so the step starts small after a restart.
  const double d0 = weightedNorm(y1_, y1_, y1_), d1 = weightedNorm(f1_, y1_, y1_);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = std::min(h0, t_stop - t1_);
  stage_ = y1_ + h0 * f1_;
  rhs(t1_ + h0, stage_, fs_);
  const double d2 = weightedNorm(fs_ - f1_, y1_, y1_) / h0;
  const double dmax = std::max(d1, d2);
  const double h1 =
      dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 1.0 / (kErrorOrder + 1.0));
  return std::min(100.0 * h0, h1);
}

bool RosenbrockIntegrator::takeStep(double t_stop) {
  const double t = t1_;
  const double remaining = t_stop - t;
  if (!(remaining > 0.0)) return false;
  double h = h_ > 0.0 ? h_ : firstStep(t_stop);
  h = std::min({h, options_.max_step_s, remaining});
  const double h_min = 1e-12 * std::max(1.0, std::abs(t));

  // The Jacobian and the time derivative by forward differences, once per step (the tries share them).
  for (int j = 0; j < n_; ++j) {
    const double delta = kSqrtEps * std::max(std::abs(y1_[j]), atol_[j] / options_.rtol);
    stage_ = y1_;
    stage_[j] += delta;
    rhs(t, stage_, fs_);
    jacobian_.col(j) = (fs_ - f1_) / delta;
  }
  ++stats_.jacobian_evals;
  const double dt = kSqrtEps * std::max(1.0, std::abs(t));
  rhs(t + dt, y1_, fs_);
  dfdt_ = (fs_ - f1_) / dt;

  while (true) {
    const bool last = h >= remaining * (1.0 - 1e-12);
    if (last) h = remaining;
    if (!factor(h)) {
      ++stats_.error_test_fails;
      rejected_ = true;
      h *= kMinFactor;
      if (h < h_min) return false;
      continue;
    }
    k1_ = f1_ + (h * kGammaTime[0]) * dfdt_;
    solve(k1_);
    k2_ = f1_ + (kC21 / h) * k1_ + (h * kGammaTime[1]) * dfdt_;
    solve(k2_);
    stage_ = y1_ + 2.0 * k1_;
    rhs(t + h, stage_, fs_);
    k3_ = fs_ + (kC31 / h) * k1_ + (kC32 / h) * k2_;
    solve(k3_);
    stage_ += k3_;
    rhs(t + h, stage_, fs_);
    k4_ = fs_ + (kC41 / h) * k1_ + (kC42 / h) * k2_ + (kC43 / h) * k3_;
    solve(k4_);
    yn_ = stage_ + k4_;
    double err = weightedNorm(k4_, y1_, yn_);
    if (!std::isfinite(err)) err = 1e10;
    // The next step by the local error's order, err^(-1/3).
    const double grow = std::clamp(kSafety / std::cbrt(std::max(err, 1e-10)), kMinFactor, kMaxFactor);
    if (err <= 1.0) {
      t0_ = t;
      y0_ = y1_;
      f0_ = f1_;
      t1_ = last ? t_stop : t + h;
      y1_ = yn_;
      rhs(t1_, y1_, f1_);
      events(t1_, y1_, g1_);
      h_ = h * (rejected_ ? std::min(1.0, grow) : grow);
      rejected_ = false;
      ++stats_.steps;
      return true;
    }
    ++stats_.error_test_fails;
    rejected_ = true;
    h *= grow;
    if (h < h_min) return false;
  }
}

bool RosenbrockIntegrator::factor(double h) {
  const int n = n_;
  double* a = lu_;
  const double diagonal = 1.0 / (h * kGamma);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a[i * n + j] = (i == j ? diagonal : 0.0) - jacobian_(i, j);
  for (int k = 0; k < n; ++k) {
    int p = k;
    for (int i = k + 1; i < n; ++i)
      if (std::abs(a[i * n + k]) > std::abs(a[p * n + k])) p = i;
    if (!(std::abs(a[p * n + k]) > 0.0) || !std::isfinite(a[p * n + k])) return false;
    pivot_[k] = p;
    if (p != k)
      for (int j = 0; j < n; ++j) std::swap(a[k * n + j], a[p * n + j]);
    const double inverse = 1.0 / a[k * n + k];
    inverse_diagonal_[k] = inverse;
    for (int i = k + 1; i < n; ++i) {
      const double l = a[i * n + k] * inverse;
      a[i * n + k] = l;
      for (int j = k + 1; j < n; ++j) a[i * n + j] -= l * a[k * n + j];
    }
  }
  return true;
}

void RosenbrockIntegrator::solve(Vec& b) const {
  const int n = n_;
  const double* a = lu_;
  for (int k = 0; k < n; ++k)
    if (pivot_[k] != k) std::swap(b[k], b[pivot_[k]]);
  for (int i = 1; i < n; ++i) {
    double sum = b[i];
    for (int j = 0; j < i; ++j) sum -= a[i * n + j] * b[j];
    b[i] = sum;
  }
  for (int i = n - 1; i >= 0; --i) {
    double sum = b[i];
    for (int j = i + 1; j < n; ++j) sum -= a[i * n + j] * b[j];
    b[i] = sum * inverse_diagonal_[i];
  }
}

void RosenbrockIntegrator::interpolate(double t, double* y) const {
  const double span = t1_ - t0_;
  if (!(span > 0.0)) {
    for (int i = 0; i < n_; ++i) y[i] = y1_[i];
    return;
  }
  // The cubic Hermite interpolant of the step's ends: third order, as the step itself.
  const double s = (t - t0_) / span;
  for (int i = 0; i < n_; ++i) {
    const double dy = y1_[i] - y0_[i];
    y[i] = (1.0 - s) * y0_[i] + s * y1_[i] +
           s * (s - 1.0) * ((1.0 - 2.0 * s) * dy + (s - 1.0) * span * f0_[i] + s * span * f1_[i]);
  }
}

double RosenbrockIntegrator::locate(double t_lo, Roots g_lo, double t_hi, Roots g_hi,
                                    std::vector<int>& roots) {
  // A secant step on the event whose crossing the chords put first, bisection when the bracket shrinks too
  // slowly (as CVODE's search does, on this integrator's interpolant).
  const double tolerance = 100.0 * std::numeric_limits<double>::epsilon() * (std::abs(t_hi) + (t1_ - t0_));
  Vec y(n_);
  double last_width = t_hi - t_lo;
  bool bisect = false;
  while (t_hi - t_lo > tolerance) {
    double t_mid = 0.5 * (t_lo + t_hi);
    if (!bisect) {
      double first = 2.0;
      for (int i = 0; i < m_; ++i)
        if (crossed(g_lo[i], g_hi[i])) first = std::min(first, g_lo[i] / (g_lo[i] - g_hi[i]));
      const double width = t_hi - t_lo;
      t_mid = t_lo + std::clamp(first, 0.0, 1.0) * width;
      t_mid = std::clamp(t_mid, t_lo + 0.5 * tolerance, t_hi - 0.5 * tolerance);
    }
    interpolate(t_mid, y.data());
    events(t_mid, y, g_mid_);
    bool any = false;
    for (int i = 0; i < m_; ++i) any = any || crossed(g_lo[i], g_mid_[i]);
    if (any) {
      t_hi = t_mid;
      g_hi = g_mid_;
    } else {
      t_lo = t_mid;
      g_lo = g_mid_;
    }
    // A secant that keeps one end fixed converges slowly: bisect whenever the bracket did not halve.
    const double width = t_hi - t_lo;
    bisect = width > 0.5 * last_width;
    last_width = width;
  }
  roots.assign(static_cast<std::size_t>(m_), 0);
  for (int i = 0; i < m_; ++i)
    if (crossed(g_lo[i], g_hi[i])) roots[static_cast<std::size_t>(i)] = g_lo[i] < 0.0 ? 1 : -1;
  return t_hi;
}

bool RosenbrockIntegrator::crossingBefore(double t_hi, const Roots& g_hi, Advance& out) {
  bool any = false;
  for (int i = 0; i < m_; ++i) any = any || crossed(g_[i], g_hi[i]);
  if (any) {
    const double t_root = locate(t_, g_, t_hi, g_hi, out.roots);
    t_ = t_root;
    interpolate(t_, y_.data());
    events(t_, y_, g_);
    out.status = Status::Root;
    out.t = t_;
    return true;
  }
  t_ = t_hi;
  if (t_hi >= t1_) {
    y_ = y1_;
  } else {
    interpolate(t_hi, y_.data());
  }
  g_ = g_hi;
  return false;
}

Integrator::Advance RosenbrockIntegrator::advance(double t_out, double t_stop) {
  Advance out;
  if (!(t_out > t_)) {
    out.status = Status::ReachedTime;
    out.t = t_;
    return out;
  }
  stepped_ = true;
  const double stop = std::max(t_out, t_stop);
  for (long steps = 0;; ++steps) {
    if (t1_ > t_) {  // what is left of the last step
      const double t_hi = std::min(t1_, t_out);
      if (t_hi < t1_) {
        interpolate(t_hi, stage_.data());
        events(t_hi, stage_, g_mid_);
      }
      if (crossingBefore(t_hi, t_hi < t1_ ? g_mid_ : g1_, out)) return out;
      if (t_hi >= t_out) {
        out.status = Status::ReachedTime;
        out.t = t_;
        return out;
      }
    }
    if (steps >= options_.max_steps || !takeStep(stop)) {
      out.status = Status::Error;
      out.t = t_;
      return out;
    }
  }
}

Integrator::Advance RosenbrockIntegrator::step(double t_stop) {
  Advance out;
  out.t = t_;
  out.status = Status::ReachedTime;
  if (!(t1_ > t_)) {
    if (!(t_stop > t_)) return out;
    stepped_ = true;
    if (!takeStep(t_stop)) {
      out.status = Status::Error;
      return out;
    }
  }
  stepped_ = true;
  const double t_hi = std::min(t1_, t_stop);
  if (t_hi < t1_) {
    interpolate(t_hi, stage_.data());
    events(t_hi, stage_, g_mid_);
  }
  if (crossingBefore(t_hi, t_hi < t1_ ? g_mid_ : g1_, out)) return out;
  out.t = t_;
  return out;
}

}  // namespace pdm
