// SPDX-License-Identifier: GPL-3.0-or-later
#include "identification/aging_forecast.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "identification/capacity_fade_filter.h"
#include "mission/seeded_random.h"
#include "pdm/error.h"
#include "uncertainty/sample_statistics.h"

namespace pdm {
namespace {

// The grid of the rate drift q (per sqrt cycle) and the regeneration time constant tau (cycles). q spans a
// fade rate that stays put (0.01: a factor 1.1 over 100 cycles) to one that may triple (0.2); tau from a
// rest that is gone after two cycles to one that lingers for a dozen.
constexpr std::array kRateDrifts{0.005, 0.01, 0.02, 0.05, 0.1};
constexpr std::array kRegenTaus{2.0, 4.0, 8.0, 16.0};
constexpr std::array kNoiseFactors{1.0, 1.5, 2.0, 3.0};
// A rise counts as a rest when it exceeds the median change by this many robust standard deviations.
constexpr double kRestSigmas = 4.0;
// Floors that keep a noise-free (synthetic) history well posed: relative to the mean capacity.
constexpr double kMinNoiseFraction = 1e-4;
constexpr double kMinRateFraction = 1e-7;
constexpr int kMinSlopeSpan = 5;  // cycles between the pairs of the robust slope

double median(std::vector<double> v) {
  const std::size_t n = v.size();
  std::nth_element(v.begin(), v.begin() + static_cast<long>(n / 2), v.end());
  const double hi = v[n / 2];
  if (n % 2) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + static_cast<long>(n / 2)));
}

struct TrainingStats {
  double noise_ah = 0.0, mean_ah = 0.0, rate_ah = 0.0;
  std::vector<bool> rest;
  std::vector<double> rise;
};

// Noise from the median absolute deviation of cycle-to-cycle changes (a change is the difference of two
// noisy capacities: sigma = MAD x 1.4826 / sqrt 2); rests are rises beyond kRestSigmas of it; the initial
// fade rate is the median slope over pairs of cycles at least kMinSlopeSpan apart (Theil-Sen, robust to
// the rests).
TrainingStats trainingStats(const CapacityHistory& h, std::size_t n) {
  TrainingStats s;
  std::vector<double> d;
  for (std::size_t i = 0; i < n; ++i) s.mean_ah += h.capacity_ah[i] / static_cast<double>(n);
  for (std::size_t i = 1; i < n; ++i)
    d.push_back((h.capacity_ah[i] - h.capacity_ah[i - 1]) / (h.cycle[i] - h.cycle[i - 1]));
  const double med = median(d);
  std::vector<double> dev;
  for (double x : d) dev.push_back(std::abs(x - med));
  const double sd = 1.4826 * median(dev);
  s.noise_ah = std::max(sd / std::sqrt(2.0), kMinNoiseFraction * s.mean_ah);
  s.rest.assign(n, false);
  s.rise.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    const double rise = h.capacity_ah[i] - h.capacity_ah[i - 1];
    if (rise > std::max(med, 0.0) + kRestSigmas * std::max(sd, s.noise_ah)) {
      s.rest[i] = true;
      s.rise[i] = rise;
    }
  }
  std::vector<double> slopes;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (h.cycle[j] - h.cycle[i] >= kMinSlopeSpan)
        slopes.push_back(-(h.capacity_ah[j] - h.capacity_ah[i]) / (h.cycle[j] - h.cycle[i]));
  const double slope = slopes.empty() ? 0.0 : median(slopes);
  s.rate_ah = std::max(slope, kMinRateFraction * s.mean_ah);
  return s;
}

// Type 7 quantile of cycles sorted ascending, infinity for "not reached": null when it needs an infinite one.
std::optional<int> quantileCycle(const std::vector<double>& v, double q) {
  const double h = (static_cast<double>(v.size()) - 1.0) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  const double frac = h - static_cast<double>(lo);
  if (!std::isfinite(v[lo]) || (frac > 0.0 && !std::isfinite(v[hi]))) return std::nullopt;
  return static_cast<int>(std::lround(v[lo] + frac * (v[hi] - v[lo])));
}

}  // namespace

double capacityAt(const CapacityHistory& h, double cycle) {
  if (cycle <= h.cycle.front()) return h.capacity_ah.front();
  if (cycle >= h.cycle.back()) return h.capacity_ah.back();
  const auto hi =
      static_cast<std::size_t>(std::lower_bound(h.cycle.begin(), h.cycle.end(), cycle) - h.cycle.begin());
  const std::size_t lo = hi - 1;
  const double w = (cycle - h.cycle[lo]) / (h.cycle[hi] - h.cycle[lo]);
  return h.capacity_ah[lo] + w * (h.capacity_ah[hi] - h.capacity_ah[lo]);
}

std::optional<int> firstCycleBelow(const CapacityHistory& h, double eol_ah) {
  for (std::size_t i = 0; i < h.size(); ++i)
    if (h.capacity_ah[i] < eol_ah) return h.cycle[i];
  return std::nullopt;
}

namespace {

// The options checked, and the forecast's frame: training rows, end-of-life capacity, horizon.
AgingForecast forecastFrame(const CapacityHistory& h, const AgingOptions& o) {
  if (o.train < 3 || static_cast<std::size_t>(o.train) > h.size())
    throw ConfigurationError("--train must be in [3, " + std::to_string(h.size()) + "] (the history's rows)",
                             "train");
  if (!(o.eol_ah > 0.0) || !std::isfinite(o.eol_ah))
    throw ConfigurationError("--eol must be a capacity > 0 Ah", "eol_ah");
  if (o.samples < 1) throw ConfigurationError("--samples must be >= 1", "samples");
  const auto n = static_cast<std::size_t>(o.train);
  AgingForecast f;
  f.train = o.train;
  f.last_train_cycle = h.cycle[n - 1];
  f.eol_ah = o.eol_ah;
  f.horizon_cycle = o.horizon_cycle > 0 ? o.horizon_cycle : 3 * h.cycle.back();
  if (f.horizon_cycle <= f.last_train_cycle)
    throw ConfigurationError(
        "--horizon must be after the last training cycle " + std::to_string(f.last_train_cycle),
        "horizon_cycle");
  return f;
}

// The filter over the training rows at every point of the (noise factor, rate drift, tau) grid; the most
// likely one wins and its settings go into `f`.
FadeFilterResult mostLikelyFilter(const CapacityHistory& h, const AgingOptions& o, const TrainingStats& st,
                                  AgingForecast& f) {
  FadeFilterSettings s;
  s.noise_ah = st.noise_ah;
  s.initial_log_rate = std::log(st.rate_ah);
  s.particles = o.samples;
  s.seed = o.seed;
  FadeFilterResult best;
  best.log_likelihood = -std::numeric_limits<double>::infinity();
  for (double nf : kNoiseFactors)
    for (double q : kRateDrifts)
      for (double tau : kRegenTaus) {
        s.rate_drift = q;
        s.regen_tau_cycles = tau;
        s.noise_ah = nf * st.noise_ah;
        FadeFilterResult r = filterCapacityFade(h, o.train, st.rest, st.rise, s);
        if (r.log_likelihood > best.log_likelihood) {
          best = std::move(r);
          f.rate_drift = q;
          f.regen_tau_cycles = tau;
          f.noise_ah = s.noise_ah;
        }
      }
  return best;
}

// Forward: every particle its own path; a cycle's capacity is what one would measure (noise included).
// The quantiles per cycle and of the end-of-life cycle go into `f`.
void forecastForward(const FadeFilterResult& best, const std::vector<double>& rises, const AgingOptions& o,
                     AgingForecast& f) {
  const int cycles = f.horizon_cycle - f.last_train_cycle;
  const std::size_t k = best.particles.size();
  std::vector<std::vector<double>> by_cycle(static_cast<std::size_t>(cycles), std::vector<double>(k));
  std::vector<double> eol(k, std::numeric_limits<double>::infinity());
  SeededRandom rng(o.seed ^ 0x5DEECE66Dull);
  for (std::size_t i = 0; i < k; ++i) {
    FadeParticle p = best.particles[i];
    for (int c = 0; c < cycles; ++c) {
      propagateFade(p, 1.0, f.rate_drift, f.regen_tau_cycles, rng.normal());
      if (!rises.empty() && rng.uniform01() < f.rest_rate_per_cycle) {
        const double rise =
            rises[static_cast<std::size_t>(rng.uniformInt(0, static_cast<long>(rises.size()) - 1))];
        p.regen_ah += rng.uniform(0.0, 2.0 * rise);
      }
      const double y = p.level_ah + p.regen_ah + f.noise_ah * rng.normal();
      by_cycle[static_cast<std::size_t>(c)][i] = y;
      if (y < o.eol_ah && !std::isfinite(eol[i])) eol[i] = f.last_train_cycle + c + 1;
    }
  }
  for (int c = 0; c < cycles; ++c) {
    std::vector<double>& v = by_cycle[static_cast<std::size_t>(c)];
    std::sort(v.begin(), v.end());
    f.predicted.push_back({f.last_train_cycle + c + 1, quantileOfSorted(v, 0.05), quantileOfSorted(v, 0.5),
                           quantileOfSorted(v, 0.95)});
  }
  if (!f.eol_in_training) {
    std::sort(eol.begin(), eol.end());
    f.eol_p5 = quantileCycle(eol, 0.05);
    f.eol_p50 = quantileCycle(eol, 0.5);
    f.eol_p95 = quantileCycle(eol, 0.95);
  }
}

}  // namespace

AgingForecast forecastAging(const CapacityHistory& h, const AgingOptions& o) {
  AgingForecast f = forecastFrame(h, o);
  const auto n = static_cast<std::size_t>(o.train);

  const TrainingStats st = trainingStats(h, n);
  f.noise_ah = st.noise_ah;
  for (std::size_t i = 0; i < n; ++i)
    if (st.rest[i]) f.rest_cycles.push_back(h.cycle[i]);
  const double span = std::max(1, h.cycle[n - 1] - h.cycle[0]);
  f.rest_rate_per_cycle = static_cast<double>(f.rest_cycles.size()) / span;

  const FadeFilterResult best = mostLikelyFilter(h, o, st, f);
  std::vector<double> rates;
  for (const FadeParticle& p : best.particles) rates.push_back(std::exp(p.log_rate));
  f.fade_rate_p50_ah = median(rates);

  if (auto seen = firstCycleBelow({h.file,
                                   {h.cycle.begin(), h.cycle.begin() + o.train},
                                   {h.capacity_ah.begin(), h.capacity_ah.begin() + o.train}},
                                  o.eol_ah)) {
    f.eol_in_training = true;
    f.eol_p5 = f.eol_p50 = f.eol_p95 = *seen;
  }
  std::vector<double> rises;
  for (std::size_t i = 0; i < n; ++i)
    if (st.rest[i]) rises.push_back(st.rise[i]);
  forecastForward(best, rises, o, f);
  return f;
}

}  // namespace pdm
