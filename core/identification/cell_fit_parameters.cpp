// SPDX-License-Identifier: GPL-3.0-or-later
#include "identification/cell_fit_parameters.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/battery_param_names.h"
#include "pdm/error.h"

namespace pdm {
namespace {

using P = BatteryParams;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The squeezed ranges. Below ~1 s nothing is seen in records of 10-20 s rows, and a pair that shrinks
// further only exploits the integrator's error (docs/battery.md).
constexpr double kMinTimeConstant_s = 1.0;
constexpr double kMaxTimeConstant_s = 1e5;
constexpr double kMinInitialSoc = 0.5;
// A start exactly at a squeezed bound (initial_soc 1) starts this fraction of the range inside it.
constexpr double kInsideFraction = 1e-3;
// Finite-difference steps: on the log scale 1e-3 (a 0.1 % change) stays well above the CVODE noise of the
// simulated voltage (rtol 1e-7 of ~4 V) while its truncation error (~h^2) is negligible.
constexpr double kLogStep = 1e-3;
constexpr double kSqueezedStep = 1e-3;
constexpr double kCbpRelativeStep = 1e-5;  // of sum |Cbp_i|, the scale of C_b

double logistic(double u) {
  return 1.0 / (1.0 + std::exp(-u));
}
double logit(double f) {
  f = std::clamp(f, kInsideFraction, 1.0 - kInsideFraction);
  return std::log(f / (1.0 - f));
}
// x in [lo, hi] from u, and back.
double squeeze(double u, double lo, double hi) {
  return lo + (hi - lo) * logistic(u);
}
double unsqueeze(double x, double lo, double hi) {
  return logit((x - lo) / (hi - lo));
}

const double kLogTauLo = std::log(kMinTimeConstant_s);
const double kLogTauHi = std::log(kMaxTimeConstant_s);

struct Spec {
  std::string_view name;
  FitScale scale;
  double P::*member;
  double P::*resistance;
};

constexpr std::array kFittable{
    Spec{"qMax", FitScale::Log, &P::qMax, nullptr},    Spec{"CMax", FitScale::Log, &P::CMax, nullptr},
    Spec{"Rs", FitScale::Log, &P::Rs, nullptr},        Spec{"Cs", FitScale::TimeConstant, &P::Cs, &P::Rs},
    Spec{"Rcp0", FitScale::Log, &P::Rcp0, nullptr},    Spec{"Ccp", FitScale::TimeConstant, &P::Ccp, &P::Rcp0},
    Spec{"Rcp1", FitScale::Log, &P::Rcp1, nullptr},    Spec{"Rcp2", FitScale::Log, &P::Rcp2, nullptr},
    Spec{"Cbp0", FitScale::Linear, &P::Cbp0, nullptr}, Spec{"Cbp1", FitScale::Linear, &P::Cbp1, nullptr},
    Spec{"Cbp2", FitScale::Linear, &P::Cbp2, nullptr}, Spec{"Cbp3", FitScale::Linear, &P::Cbp3, nullptr},
    Spec{"Rp", FitScale::Log, &P::Rp, nullptr},
};

const Spec* findSpec(std::string_view name) {
  for (const Spec& s : kFittable)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace

std::vector<std::string> CellFitParameters::defaultNames() {
  return {"qMax", "CMax", "Rs", "Cs", "Rcp0", "Rcp1", "Rcp2"};
}

std::string CellFitParameters::fittableNameList() {
  std::string s;
  for (const Spec& spec : kFittable) s += (s.empty() ? "" : ", ") + std::string(spec.name);
  return s + ", " + std::string(kInitialSocName);
}

CellFitParameters::CellFitParameters(std::vector<std::string> names, const BatteryCellFile& start)
    : names_(std::move(names)), start_(start) {
  if (names_.empty()) throw ConfigurationError("no parameters to fit", "fit");
  for (std::size_t i = 0; i < names_.size(); ++i) {
    const std::string& name = names_[i];
    if (std::find(names_.begin(), names_.begin() + static_cast<long>(i), name) !=
        names_.begin() + static_cast<long>(i))
      throw ConfigurationError("--fit names " + name + " twice", name);
    Entry e{FitScale::Linear};
    double z = 0.0, h = kLogStep;
    if (name == kInitialSocName) {
      e.scale = FitScale::Soc;
      z = unsqueeze(start.initial_soc, kMinInitialSoc, 1.0);
      h = kSqueezedStep;
    } else if (const Spec* s = findSpec(name)) {
      e.scale = s->scale;
      e.member = s->member;
      e.resistance = s->resistance;
      const double x = start.params.*s->member;
      if (s->scale == FitScale::Log) {
        if (!(x > 0.0)) throw ConfigurationError(name + " must start > 0 to be fitted on a log scale", name);
        z = std::log(x);
      } else if (s->scale == FitScale::TimeConstant) {
        z = unsqueeze(std::log(x * start.params.*s->resistance), kLogTauLo, kLogTauHi);
        h = kSqueezedStep;
      } else {
        const P& p = start.params;
        z = x;
        h = kCbpRelativeStep * (std::abs(p.Cbp0) + std::abs(p.Cbp1) + std::abs(p.Cbp2) + std::abs(p.Cbp3));
      }
    } else if (findBatteryParam(name)) {
      throw ConfigurationError(
          name + " cannot be fitted: the terminal voltage does not depend on it (fittable: " +
              fittableNameList() + ")",
          name);
    } else {
      throw ConfigurationError(
          "unknown battery parameter \"" + name + "\" (fittable: " + fittableNameList() + ")", name);
    }
    entries_.push_back(e);
    z0_.push_back(z);
    step_.push_back(h);
  }
  // A time constant whose resistance is fitted too follows that resistance (Cs = tau / Rs at the new Rs).
  for (Entry& e : entries_) {
    if (e.scale != FitScale::TimeConstant) continue;
    for (std::size_t j = 0; j < entries_.size(); ++j)
      if (entries_[j].member == e.resistance) e.resistance_index = static_cast<int>(j);
  }
}

BatteryCellFile CellFitParameters::cellAt(const double* z) const {
  BatteryCellFile c = start_;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    if (e.scale == FitScale::Soc)
      c.initial_soc = squeeze(z[i], kMinInitialSoc, 1.0);
    else if (e.scale == FitScale::Log)
      c.params.*e.member = std::exp(z[i]);
    else if (e.scale == FitScale::Linear)
      c.params.*e.member = z[i];
  }
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    if (e.scale == FitScale::TimeConstant)
      c.params.*e.member = std::exp(squeeze(z[i], kLogTauLo, kLogTauHi)) / (c.params.*e.resistance);
  }
  return c;
}

double CellFitParameters::valueOf(const BatteryCellFile& cell, int i) const {
  const Entry& e = entries_.at(static_cast<std::size_t>(i));
  return e.scale == FitScale::Soc ? cell.initial_soc : cell.params.*e.member;
}

std::vector<double> CellFitParameters::standardErrors(const BatteryCellFile& at,
                                                      const std::vector<double>& cov_z) const {
  const std::size_t n = entries_.size();
  if (cov_z.size() != n * n) return {};
  // Row i of G = d x_i / d z: x = e^z (Log); x = e^s(z) / R with s the squeeze onto [ln tau_lo, ln tau_hi]
  // (TimeConstant; -x in R's column when R is fitted on its log scale); x = squeeze(z) (Soc); x = z
  // (Linear). Var x = G Cov G^T.
  std::vector<double> se(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> g(n, 0.0);
    const Entry& e = entries_[i];
    const double x = valueOf(at, static_cast<int>(i));
    if (e.scale == FitScale::Linear) {
      g[i] = 1.0;
    } else if (e.scale == FitScale::Soc) {
      const double f = (x - kMinInitialSoc) / (1.0 - kMinInitialSoc);
      g[i] = (1.0 - kMinInitialSoc) * f * (1.0 - f);
    } else if (e.scale == FitScale::TimeConstant) {
      const double tau = x * (at.params.*e.resistance);
      const double f = (std::log(tau) - kLogTauLo) / (kLogTauHi - kLogTauLo);
      g[i] = x * (kLogTauHi - kLogTauLo) * f * (1.0 - f);
      if (e.resistance_index >= 0) g[static_cast<std::size_t>(e.resistance_index)] = -x;
    } else {
      g[i] = x;
    }
    double var = 0.0;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b) var += g[a] * cov_z[a * n + b] * g[b];
    se[i] = var >= 0.0 ? std::sqrt(var) : std::numeric_limits<double>::quiet_NaN();
  }
  return se;
}

}  // namespace pdm
