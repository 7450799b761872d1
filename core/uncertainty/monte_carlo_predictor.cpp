// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/monte_carlo_predictor.h"

#include <chrono>
#include <mutex>
#include <stdexcept>

#include "mission/mission_flight.h"
#include "parallel/worker_pool.h"
#include "pdm/error.h"
#include "uncertainty/sample_drawer.h"
#include "uncertainty/sample_set.h"

namespace pdm {

MonteCarloResult predictMonteCarlo(const std::shared_ptr<const ReplanningProblem>& nominal,
                                   const UncertaintySettings& settings, const std::vector<int>& route,
                                   const MonteCarloOptions& options) {
  if (!options.valid())
    throw ConfigurationError("Monte Carlo: samples, threads >= 1 and risk in (0, 1)", "MonteCarloOptions");
  const auto started = std::chrono::steady_clock::now();
  const SampleDrawer drawer(*nominal, settings);
  const auto n = static_cast<std::size_t>(options.samples);
  std::vector<SampleOutcome> outcomes(n);
  std::vector<SampleTrack> tracks(options.curves ? n : 0);
  std::vector<bool> done(n, false);
  std::mutex done_mutex;
  int finished = 0;
  WorkerPool pool(options.threads);
  pool.parallelFor(n, [&](std::size_t i) {
    if (options.control.stopRequested()) return;
    const auto sample = options.sample
                            ? options.sample(i)
                            : SampleSet::makeSample(*nominal, drawer, settings, options.seed, options.stream, i);
    auto sim = sample->makeSimulator(options.curves ? options.curve_dt_s : 0.0);
    Trajectory* record = options.curves ? &tracks[i].trajectory : nullptr;
    const RouteOutcome flight = flyRoute(*sim, sample->scenario, sample->start, route, record);
    outcomes[i] = sampleOutcome(*sample->model, flight);
    if (options.curves) {
      tracks[i].failed = !flight.ok();
      tracks[i].failure_time_s = flight.failure_time_s;
    }
    std::lock_guard lock(done_mutex);  // also keeps the reports in the order of `finished`
    done[i] = true;
    ++finished;
    options.control.report(finished, options.samples);
  });
  MonteCarloResult r;
  r.cancelled = finished < options.samples;
  for (std::size_t i = 0; i < n; ++i)
    if (done[i]) r.outcomes.push_back(outcomes[i]);
  r.summary = summarizeOutcomes(r.outcomes, options.seed, options.risk);
  if (options.curves && !r.cancelled) {
    const double dt = options.curve_dt_s > 0.0 ? options.curve_dt_s : nominal->sim_options.dt_s;
    r.curves = bandedCurves(tracks, nominal->start.t_s, dt, options.band_quantiles);
  }
  r.summary.threads = options.threads;
  r.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

}  // namespace pdm
