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
#include "sim/cvode_integrator.h"
#include "sim/flight_dynamics.h"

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

// The replanning problem of paper-10 with the integrator of the benchmark's argument (0: CVODE, the
// reference; 1: the RODAS3 method of the planning samples, sim/rosenbrock_integrator.h).
std::shared_ptr<const ReplanningProblem> paper10Problem(const benchmark::State& state) {
  auto problem = std::make_shared<ReplanningProblem>(*buildReplanningProblem(paper10()));
  problem->sim_options.integrator = state.range(0) == 1 ? IntegratorKind::Rosenbrock : IntegratorKind::Cvode;
  return problem;
}

void BM_OneLeg(benchmark::State& state) {
  const auto problem = paper10Problem(state);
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
  state.counters["time_per_step"] =
      benchmark::Counter(static_cast<double>(sim->integratorSteps() - steps0),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_OneLeg)->ArgName("rosenbrock")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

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
  const auto problem = paper10Problem(state);
  for (auto _ : state) {
    RouteEvaluator ev(problem);
    Evaluation e = ev.evaluate({4, 8, 5, 1});
    benchmark::DoNotOptimize(e.reward);
  }
}
BENCHMARK(BM_Paper10EvaluateUncached)->ArgName("rosenbrock")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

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

// A linear stand-in for the flight's six states at a constant current: the battery's own RC pairs (about 1 s
// and 13 s), the bulk charge, three temperatures relaxing over minutes, and six event functions that never
// cross. Its right-hand side costs next to nothing, so integrating it is what CVODE itself costs per step on
// a system of this size, stiffness and tolerance: the floor under a leg (docs/benchmarks.md, "The
// simulator").
class LinearSixStates final : public OdeSystem {
 public:
  explicit LinearSixStates(const BatteryParams& b) : tau_cp_s_(b.Rcp0 * b.Ccp), tau_s_s_(b.Rs * b.Cs) {}
  [[nodiscard]] int size() const override { return kStateSize; }
  void derivatives(double, const double* y, double* dy) override {
    constexpr double kCurrent_a = 20.0, kTau_thermal_s = 300.0, kRise_k = 30.0;
    dy[0] = -kCurrent_a;
    dy[1] = kCurrent_a - y[1] / tau_cp_s_;
    dy[2] = kCurrent_a - y[2] / tau_s_s_;
    for (int i = 3; i < kStateSize; ++i) dy[i] = (300.0 + kRise_k - y[i]) / kTau_thermal_s;
  }
  [[nodiscard]] int rootCount() const override { return kRootCount; }
  void roots(double, const double* y, double* g) override {
    for (int i = 0; i < kRootCount; ++i) g[i] = 1e6 - y[i % kStateSize];
  }

 private:
  double tau_cp_s_, tau_s_s_;
};

// One reset and as many CVODE steps as BM_OneLeg takes (30), with the simulator's tolerances and largest
// step.
void Baseline_CvodeStepsOfALeg(benchmark::State& state) {
  const auto problem = buildReplanningProblem(paper10());
  const BatteryModel& b = problem->model->battery();
  const SimulatorOptions& so = problem->sim_options;
  IntegratorOptions o;
  o.rtol = so.rtol;
  o.max_step_s = so.max_step_s > 0.0 ? so.max_step_s : so.dt_s;
  const double dv = so.voltage_tolerance_v, dk = so.temperature_tolerance_k;
  o.atol = {dv * b.bulkCapacitance(0.5), dv * b.params().Ccp, dv * b.params().Cs, dk, dk, dk};
  LinearSixStates system(b.params());
  CvodeIntegrator integrator(system, o);
  auto y0 = problem->start.toArray();
  for (auto _ : state) {
    integrator.reset(0.0, y0.data());
    for (int k = 0; k < 30; ++k) integrator.step(1e6);
    benchmark::DoNotOptimize(integrator.state()[0]);
  }
  state.counters["steps"] =
      static_cast<double>(integrator.totalSteps()) / static_cast<double>(state.iterations());
  state.counters["time_per_step"] =
      benchmark::Counter(static_cast<double>(integrator.totalSteps()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(Baseline_CvodeStepsOfALeg)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pdm
