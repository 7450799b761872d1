// SPDX-License-Identifier: GPL-3.0-or-later
#include "identification/capacity_fade_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "mission/seeded_random.h"
#include "pdm/error.h"

namespace pdm {
namespace {

// Systematic resampling (one uniform draw): low variance, and the order of particles decides ties, so the
// result is a deterministic function of the seed.
void resample(std::vector<FadeParticle>& ps, const std::vector<double>& w, double total, SeededRandom& rng) {
  const std::size_t n = ps.size();
  std::vector<FadeParticle> out;
  out.reserve(n);
  const double step = total / static_cast<double>(n);
  double u = rng.uniform01() * step, cum = w[0];
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (cum < u && j + 1 < n) cum += w[++j];
    out.push_back(ps[j]);
    u += step;
  }
  ps = std::move(out);
}

}  // namespace

void propagateFade(FadeParticle& p, double cycles, double rate_drift, double regen_tau_cycles,
                   double normal_draw) {
  p.log_rate += rate_drift * std::sqrt(cycles) * normal_draw;
  p.level_ah -= std::exp(p.log_rate) * cycles;
  p.regen_ah *= std::exp(-cycles / regen_tau_cycles);
}

FadeFilterResult filterCapacityFade(const CapacityHistory& h, int train, const std::vector<bool>& rest_rows,
                                    const std::vector<double>& rise_ah, const FadeFilterSettings& s) {
  const auto n = static_cast<std::size_t>(train);
  if (train < 2 || n > h.size() || rest_rows.size() < n || rise_ah.size() < n || s.particles < 1)
    throw ConfigurationError("filterCapacityFade: sizes disagree");
  SeededRandom rng(s.seed);
  FadeFilterResult r;
  std::vector<FadeParticle>& ps = r.particles;
  ps.resize(static_cast<std::size_t>(s.particles));
  // The first capacity is measured with noise sigma: the level starts within it.
  for (FadeParticle& p : ps) {
    p.level_ah = h.capacity_ah[0] + s.noise_ah * rng.normal();
    p.log_rate = s.initial_log_rate + s.initial_log_rate_sd * rng.normal();
  }
  std::vector<double> w(ps.size());
  const double log_norm = -std::log(s.noise_ah * std::sqrt(2.0 * std::numbers::pi));
  for (std::size_t k = 1; k < n; ++k) {
    const double dk = h.cycle[k] - h.cycle[k - 1];
    const double y = h.capacity_ah[k];
    double best = -INFINITY;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      FadeParticle& p = ps[i];
      propagateFade(p, dk, s.rate_drift, s.regen_tau_cycles, rng.normal());
      if (rest_rows[k]) p.regen_ah += rng.uniform(0.0, 2.0 * rise_ah[k]);
      const double e = (y - p.level_ah - p.regen_ah) / s.noise_ah;
      w[i] = -0.5 * e * e;
      best = std::max(best, w[i]);
    }
    double total = 0.0;
    for (double& x : w) total += (x = std::exp(x - best));
    r.log_likelihood += best + std::log(total / static_cast<double>(ps.size())) + log_norm;
    resample(ps, w, total, rng);
  }
  return r;
}

}  // namespace pdm
