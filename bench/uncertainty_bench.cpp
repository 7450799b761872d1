// SPDX-License-Identifier: GPL-3.0-or-later
// Uncertainty benchmarks (issue 10): reported, never asserted. On the bundled preset paper-10wp-uncertain and
// the route 4, 8, 9, 7, 1, in one process:
//  - Baseline_UncachedCall: one uncached deterministic call of the route (the forecast wind included),
//  - MonteCarloPerSample: Monte Carlo on one thread, per sample (target <= 1.2x the baseline),
//  - MonteCarlo1000/threads: 1000 samples on 1 and 2 threads (target: 2 threads >= 1.7x faster),
//  - GustsAndNoisePerSample: the same with gusts and process noise (their 1 s grid costs more),
//  - GustsInAFencePerSample: the same route in gusts inside paper-10wp-fenced's fence,
//  - ExactRisk / BeamRisk: risk-aware planning at risk 0.05 on 100 samples (targets 10 s / 2 s).
#include <benchmark/benchmark.h>

#include "io/scenario_io.h"
#include "mission/replanning_problem.h"
#include "mission/route_evaluator.h"
#include "planning/planner_registry.h"
#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty/monte_carlo_predictor.h"

namespace pdm {
namespace {

const std::vector<int> kRoute{4, 8, 9, 7, 1};

Scenario preset() {
  ScenarioLoadResult r =
      loadScenarioFile(std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp-uncertain.json");
  if (!r.ok()) throw std::runtime_error("cannot load paper-10wp-uncertain");
  return *r.scenario;
}

void Baseline_UncachedCall(benchmark::State& state) {
  const auto problem = buildReplanningProblem(preset());
  for (auto _ : state) {
    RouteEvaluator ev(problem);
    benchmark::DoNotOptimize(ev.evaluate(kRoute).reward);
  }
}
BENCHMARK(Baseline_UncachedCall)->Unit(benchmark::kMicrosecond);

// Monte Carlo of kRoute in `scenario` (the preset unless given) under `u`.
void monteCarlo(benchmark::State& state, const UncertaintySettings& u, int samples, int threads,
                const Scenario& scenario = preset()) {
  const auto problem = buildReplanningProblem(scenario);
  MonteCarloOptions o;
  o.samples = samples;
  o.threads = threads;
  for (auto _ : state) benchmark::DoNotOptimize(predictMonteCarlo(problem, u, kRoute, o).summary.failures);
  state.counters["per_sample_us"] =
      benchmark::Counter(static_cast<double>(samples) * 1e-6,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void MonteCarloPerSample(benchmark::State& state) {
  monteCarlo(state, *preset().uncertainty, 100, 1);
}
BENCHMARK(MonteCarloPerSample)->Unit(benchmark::kMillisecond);

void MonteCarlo1000(benchmark::State& state) {
  monteCarlo(state, *preset().uncertainty, 1000, static_cast<int>(state.range(0)));
}
BENCHMARK(MonteCarlo1000)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void GustsAndNoisePerSample(benchmark::State& state) {
  UncertaintySettings u = *preset().uncertainty;
  u.wind.gust_sigma_mps = 1.0;
  u.process_noise = {1e-4, 0.02};
  monteCarlo(state, u, 100, 1);
}
BENCHMARK(GustsAndNoisePerSample)->Unit(benchmark::kMillisecond);

// The same route in paper-10wp-fenced, the preset's uncertainty with gusts of 1.5 m/s: a fenced flight in
// gusts checks every segment's track against the fence with a bound on the gusts (sim/simulator.cpp).
void GustsInAFencePerSample(benchmark::State& state) {
  ScenarioLoadResult r = loadScenarioFile(std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp-fenced.json");
  if (!r.ok()) {
    state.SkipWithError("cannot load paper-10wp-fenced");
    return;
  }
  UncertaintySettings u = *preset().uncertainty;
  u.wind.gust_sigma_mps = 1.5;
  monteCarlo(state, u, 100, 1, *r.scenario);
}
BENCHMARK(GustsInAFencePerSample)->Unit(benchmark::kMillisecond);

void plan(benchmark::State& state, const char* planner) {
  const Scenario sc = preset();
  ChanceOptions c;
  c.samples = 100;
  c.risk = 0.05;
  c.threads = static_cast<int>(state.range(0));
  const PlannerRegistry registry = makePlannerRegistry();
  for (auto _ : state) {
    const auto problem = chanceConstrainedProblem(buildReplanningProblem(sc), *sc.uncertainty, c);
    const PlanResult r = registry.create(planner, registry.paramsFor(planner))->solve(problem, {}, nullptr);
    state.counters["reward"] = r.best_reward;
    state.counters["failures"] = r.best.failures;
    state.counters["legs"] = static_cast<double>(r.counters.legs);
  }
}
void ExactRisk(benchmark::State& state) {
  plan(state, "exact");
}
BENCHMARK(ExactRisk)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
void BeamRisk(benchmark::State& state) {
  plan(state, "beam");
}
BENCHMARK(BeamRisk)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace pdm
