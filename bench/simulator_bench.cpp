// SPDX-License-Identifier: GPL-3.0-or-later
// Simulator benchmarks (issue: foundation). Reported, never asserted:
//  - one leg (targets <= 50 us),
//  - a whole paper-10 route call as the paper counts it (target: 10x faster than the paper's 5-10 ms),
//  - a 25-waypoint route.
// The baseline in the same process is a single RK4 step loop over the same dynamics ("Baseline_*"), so the
// ratios are comparable across machines.
#include <benchmark/benchmark.h>

#include <cmath>

#include "io/scenario_io.h"
#include "mission/mission_flight.h"
#include "mission/replanning_problem.h"
#include "mission/route_evaluator.h"

namespace pdm {
namespace {

Scenario paper10() {
  ScenarioLoadResult r = loadScenarioFile(std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp.json");
  if (!r.ok()) throw std::runtime_error("cannot load paper-10wp");
  return *r.scenario;
}

// 25 waypoints on a ring around home (deterministic), healthy vehicle, a route through all of them.
Scenario ring25() {
  Scenario s = paper10();
  s.waypoints.resize(1);
  s.faults.clear();
  s.initial_route = {1};
  for (int i = 0; i < 24; ++i) {
    Waypoint w;
    w.id = i + 2;
    const double a = 2.0 * 3.14159265358979 * i / 24.0;
    w.x_m = 1500.0 * std::cos(a) + 300.0 * std::sin(7.0 * a);
    w.y_m = 1500.0 * std::sin(a) + 300.0 * std::cos(5.0 * a);
    w.z_m = 400.0 + 150.0 * std::sin(3.0 * a);
    w.airspeed_mps = 30.0 + 5.0 * (i % 3);
    w.bank_deg = 20.0 + 5.0 * (i % 2);
    w.reward = 10;
    s.waypoints.push_back(w);
    s.initial_route.push_back(w.id);
  }
  s.initial_route.push_back(1);
  return s;
}

void BM_OneLeg(benchmark::State& state) {
  const Scenario sc = paper10();
  const auto problem = buildReplanningProblem(sc);
  auto sim = problem->makeSimulator();
  const Waypoint& target = problem->waypoint(4);
  const long steps0 = sim->integratorSteps();
  for (auto _ : state) {
    LegOutcome leg = sim->flyLeg(problem->start, target);
    benchmark::DoNotOptimize(leg.end.t_s);
  }
  const double n = static_cast<double>(state.iterations());
  const auto& st = sim->integratorStats();
  state.counters["steps_per_leg"] = static_cast<double>(sim->integratorSteps() - steps0) / n;
  state.counters["rhs_per_leg"] = static_cast<double>(st.rhs_evals) / n;
  state.counters["newton_per_leg"] = static_cast<double>(st.newton_iters) / n;
  state.counters["jac_per_leg"] = static_cast<double>(st.jacobian_evals) / n;
  state.counters["roots_per_leg"] = static_cast<double>(st.root_evals) / n;
}
BENCHMARK(BM_OneLeg)->Unit(benchmark::kMicrosecond);

// One paper-style simulator call on paper-10: the whole initial route from take-off, healthy (10 legs).
void BM_Paper10WholeRoute(benchmark::State& state) {
  Scenario sc = paper10();
  sc.faults.clear();
  auto model = std::make_shared<const VehicleModel>(sc.vehicle, sc.home.alt_amsl_m);
  Simulator sim(model, simulatorOptions(sc));
  for (auto _ : state) {
    InitialFlight f = flyInitialRoute(sim, sc, false);
    benchmark::DoNotOptimize(f.outcome.end.t_s);
  }
  state.counters["legs"] = 10;
}
BENCHMARK(BM_Paper10WholeRoute)->Unit(benchmark::kMicrosecond);

// A call as planners make it: a fresh (uncached) evaluator flying a 6-leg route after the fault.
void BM_Paper10EvaluateUncached(benchmark::State& state) {
  const auto problem = buildReplanningProblem(paper10());
  for (auto _ : state) {
    RouteEvaluator ev(problem);
    Evaluation e = ev.evaluate({4, 8, 5, 1});
    benchmark::DoNotOptimize(e.reward);
  }
}
BENCHMARK(BM_Paper10EvaluateUncached)->Unit(benchmark::kMicrosecond);

void BM_Ring25WholeRoute(benchmark::State& state) {
  const Scenario sc = ring25();
  auto model = std::make_shared<const VehicleModel>(sc.vehicle, sc.home.alt_amsl_m);
  Simulator sim(model, simulatorOptions(sc));
  for (auto _ : state) {
    InitialFlight f = flyInitialRoute(sim, sc, false);
    benchmark::DoNotOptimize(f.outcome.end.t_s);
  }
  state.counters["legs"] = 25;
}
BENCHMARK(BM_Ring25WholeRoute)->Unit(benchmark::kMicrosecond);

// Baseline: the dynamics' right-hand side alone, 1000 evaluations (what one leg costs without a solver).
void Baseline_RightHandSide1000(benchmark::State& state) {
  const auto problem = buildReplanningProblem(paper10());
  FlightDynamics f(*problem->model);
  const LegPlan plan = problem->makeSimulator()->planLeg(problem->start, problem->waypoint(4));
  f.setSegment(plan.segments.back(), problem->start.drive, 0.0);
  auto y = problem->start.toArray();
  std::array<double, kStateSize> dy{};
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {
      f.derivatives(0.0, y.data(), dy.data());
      y[kQb] -= 1e-9 * dy[kQb];
    }
    benchmark::DoNotOptimize(dy);
  }
}
BENCHMARK(Baseline_RightHandSide1000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pdm
