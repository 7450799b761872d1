// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/unscented_predictor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>

#include "mission/mission_flight.h"
#include "parallel/worker_pool.h"
#include "uncertainty/sample_drawer.h"
#include "uncertainty/sample_problem.h"

namespace pdm {
namespace {

constexpr double kZ95 = 1.6448536269514722;  // the standard normal's 95 % quantile

struct Weights {
  std::vector<double> mean, cov;
};

Weights weightsFor(std::size_t n) {
  Weights w;
  if (n == 0) return {{1.0}, {1.0}};
  const double alpha = 1.0, beta = 2.0, kappa = 0.0;
  const double lambda = alpha * alpha * (static_cast<double>(n) + kappa) - static_cast<double>(n);
  const double c = static_cast<double>(n) + lambda;
  w.mean.assign(2 * n + 1, 0.5 / c);
  w.cov = w.mean;
  w.mean[0] = lambda / c;
  w.cov[0] = lambda / c + (1.0 - alpha * alpha + beta);
  return w;
}

Summary meanAndSpread(const std::vector<double>& y, const Weights& w) {
  double mean = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) mean += w.mean[i] * y[i];
  double var = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) var += w.cov[i] * (y[i] - mean) * (y[i] - mean);
  const double sd = std::sqrt(std::max(0.0, var));
  Summary s;
  s.mean = s.p50 = mean;
  s.p5 = mean - kZ95 * sd;
  s.p95 = mean + kZ95 * sd;
  s.p25 = mean - 0.6744897501960817 * sd;
  s.p75 = mean + 0.6744897501960817 * sd;
  return s;
}

// Each sigma point's track on a common grid (held after its end), then mean and spread per time.
BandedCurves unscentedCurves(const ReplanningProblem& nominal, const std::vector<Trajectory>& tracks,
                             const Weights& w, double curve_dt_s) {
  const std::size_t points = tracks.size();
  double t_end = nominal.start.t_s;
  for (const Trajectory& t : tracks)
    if (!t.samples.empty()) t_end = std::max(t_end, t.samples.back().t_s);
  const double dt = curve_dt_s > 0.0 ? curve_dt_s : nominal.sim_options.dt_s;
  BandedCurves c;
  for (double t = nominal.start.t_s;; t += dt) {
    c.t_s.push_back(std::min(t, t_end));
    if (t >= t_end - 1e-9) break;
  }
  c.alive_fraction.assign(c.t_s.size(), 1.0);
  std::vector<std::size_t> cursor(points, 0);
  std::vector<std::vector<double>> y(kBandQuantities, std::vector<double>(points, 0.0));
  for (std::size_t k = 0; k < c.t_s.size(); ++k) {
    for (std::size_t p = 0; p < points; ++p) {
      const auto& samples = tracks[p].samples;
      std::size_t& j = cursor[p];
      while (j + 1 < samples.size() && samples[j + 1].t_s <= c.t_s[k] + 1e-9) ++j;
      for (std::size_t q = 0; q < kBandQuantities; ++q)
        y[q][p] = samples.empty() ? 0.0 : bandValue(samples[j], static_cast<BandQuantity>(q));
    }
    for (std::size_t q = 0; q < kBandQuantities; ++q) {
      const Summary m = meanAndSpread(y[q], w);
      c.bands[q].p5.push_back(m.p5);
      c.bands[q].p50.push_back(m.p50);
      c.bands[q].p95.push_back(m.p95);
      c.bands[q].mean.push_back(m.mean);
    }
  }
  return c;
}

}  // namespace

UnscentedResult predictUnscented(const std::shared_ptr<const ReplanningProblem>& nominal,
                                 const UncertaintySettings& settings, const std::vector<int>& route,
                                 const UnscentedOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const SampleDrawer drawer(*nominal, settings);
  const std::size_t n = drawer.dimensions();
  const double spread = std::sqrt(static_cast<double>(n));  // sqrt(n + lambda) with lambda = 0
  const std::size_t points = 2 * n + 1;
  const Weights w = weightsFor(n);
  std::vector<SampleOutcome> out(points);
  std::vector<Trajectory> tracks(options.curves ? points : 0);
  std::mutex done_mutex;
  long finished = 0;
  WorkerPool pool(options.threads);
  pool.parallelFor(points, [&](std::size_t p) {
    if (options.control.stopRequested()) return;
    std::vector<double> z(n, 0.0);
    if (p > 0) z[(p - 1) % n] = p <= n ? spread : -spread;
    const auto sample = makeSampleProblem(*nominal, drawer.at(z), nullptr);
    auto sim = sample->makeSimulator(options.curves ? options.curve_dt_s : 0.0);
    const RouteOutcome flight =
        flyRoute(*sim, sample->scenario, sample->start, route, options.curves ? &tracks[p] : nullptr);
    out[p] = sampleOutcome(*sample->model, flight);
    const std::lock_guard lock(done_mutex);
    options.control.report(++finished, static_cast<long>(points));
  });

  UnscentedResult r;
  r.cancelled = finished < static_cast<long>(points);
  r.sigma_points = static_cast<int>(points);
  r.left_out_paths = settings.wind.gust_sigma_mps > 0.0 || settings.process_noise.soc_per_sqrt_s > 0.0 ||
                     settings.process_noise.temp_c_per_sqrt_s > 0.0;
  PredictionSummary& s = r.summary;
  s.method = PredictionMethod::Unscented;
  s.samples = static_cast<int>(points);
  s.risk = options.risk;
  s.within_risk = !out[0].failed();
  auto of = [&](const std::function<double(const SampleOutcome&)>& get) {
    std::vector<double> y;
    for (const SampleOutcome& o : out) y.push_back(get(o));
    return meanAndSpread(y, w);
  };
  s.reward = of([](const SampleOutcome& o) { return o.reward; });
  s.reward_collected = of([](const SampleOutcome& o) { return o.reward_collected; });
  s.soc_end = of([](const SampleOutcome& o) { return o.soc_end; });
  s.max_motor_temp_c = of([](const SampleOutcome& o) { return o.max_motor_temp_c; });
  s.duration_s = of([](const SampleOutcome& o) { return o.duration_s; });
  s.energy_index_end = of([](const SampleOutcome& o) { return o.energy_index_end; });
  s.health_index_end = of([](const SampleOutcome& o) { return o.health_index_end; });
  s.margin = of([](const SampleOutcome& o) { return o.margin; });
  if (options.curves && !r.cancelled) r.curves = unscentedCurves(*nominal, tracks, w, options.curve_dt_s);
  s.threads = options.threads;
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

}  // namespace pdm
