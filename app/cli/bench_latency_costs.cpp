// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_latency_costs.h"

#include <array>
#include <functional>

#include "bench_runner.h"
#include "io/number_text.h"
#include "mission/route_evaluator.h"
#include "sim/flight_dynamics.h"
#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty/monte_carlo_predictor.h"
#include "uncertainty/sample_set.h"

namespace pdm::cli {
namespace {

constexpr double kMinCpu_s = 0.5;
constexpr int kSamples = 100;
const std::vector<int> kRoute{4, 8, 9, 7, 1};
const std::vector<int> kCall{4, 8, 5, 1};
constexpr int kLegTarget = 4;

// Keeps a result alive, so the measured work is not optimised away.
volatile double g_sink = 0.0;
void keep(double v) {
  g_sink = v;
}

double seconds(const timespec& a, const timespec& b) {
  return static_cast<double>(b.tv_sec - a.tv_sec) + 1e-9 * static_cast<double>(b.tv_nsec - a.tv_nsec);
}

// CPU seconds per call of `f`, repeated until kMinCpu_s have passed (at least once).
double cpuPerCall(const std::function<void()>& f) {
  const CpuWallClock clock;
  long n = 0;
  do {
    f();
    ++n;
  } while (clock.cpuSeconds() < kMinCpu_s);
  return clock.cpuSeconds() / static_cast<double>(n);
}

// Today's numerics, or the new path's as its planning samples have them (the longer step, RODAS3).
std::shared_ptr<const ReplanningProblem> pathProblem(const Scenario& sc, bool today) {
  const auto p = buildReplanningProblem(sc);
  return today ? withReferenceNumerics(*p) : withPlanningNumerics(*p);
}

}  // namespace

CpuWallClock::CpuWallClock() {
  clock_gettime(CLOCK_MONOTONIC, &wall0_);
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu0_);
}

double CpuWallClock::wallSeconds() const {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return seconds(wall0_, now);
}

double CpuWallClock::cpuSeconds() const {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return seconds(cpu0_, now);
}

std::vector<SampleCostRow> measureSampleCosts(const Scenario& preset) {
  const UncertaintySettings calm = *preset.uncertainty;
  UncertaintySettings gusts = calm, noise = calm, both = calm;
  gusts.wind.gust_sigma_mps = both.wind.gust_sigma_mps = 1.0;
  noise.process_noise = both.process_noise = {1e-4, 0.02};
  const std::pair<const char*, const UncertaintySettings*> kinds[] = {{"calm (the preset)", &calm},
                                                                      {"gusts 1 m/s", &gusts},
                                                                      {"process noise", &noise},
                                                                      {"gusts and process noise", &both}};
  std::vector<SampleCostRow> rows;
  for (bool today : {true, false}) {
    const auto nominal = pathProblem(preset, today);
    double calm_us = 0.0;
    for (const auto& [label, u] : kinds) {
      MonteCarloOptions o;
      o.samples = kSamples;
      o.seed = preset.simulation.seed;
      MonteCarloResult r;
      SampleCostRow row;
      row.sample = label;
      row.path = today ? "today" : "new";
      row.us_per_sample = 1e6 * cpuPerCall([&] { r = predictMonteCarlo(nominal, *u, kRoute, o); }) / kSamples;
      if (calm_us == 0.0) calm_us = row.us_per_sample;
      row.vs_calm = row.us_per_sample / calm_us;
      row.failures = r.summary.failures.value_or(0);
      row.samples = kSamples;
      row.soc_end_mean = r.summary.soc_end.mean;
      row.max_motor_temp_mean_c = r.summary.max_motor_temp_c.mean;
      rows.push_back(row);
    }
  }
  return rows;
}

std::vector<LegCostRow> measureLegCosts(const Scenario& preset) {
  Scenario still = preset;
  still.environment.reset();
  still.uncertainty.reset();
  still.simulation.mode = SimulationMode::Deterministic;
  UncertaintySettings rough = *preset.uncertainty;
  rough.wind.gust_sigma_mps = 1.0;
  rough.process_noise = {1e-4, 0.02};
  std::vector<LegCostRow> rows;
  for (bool today : {true, false}) {
    const char* path = today ? "today" : "new";
    const auto calm = pathProblem(still, today), windy = pathProblem(preset, today);
    const SampleSet noisy(windy, rough, preset.simulation.seed, SampleStream::Planning, 1);
    auto leg = [&](const char* what, const std::shared_ptr<const ReplanningProblem>& p) {
      auto sim = p->makeSimulator();
      const long steps0 = sim->integratorSteps();
      long n = 0;
      const double cpu = cpuPerCall([&] {
        keep(sim->flyLeg(p->start, p->waypoint(kLegTarget)).end.t_s);
        ++n;
      });
      rows.push_back({what, path, 1e6 * cpu, static_cast<double>(sim->integratorSteps() - steps0) / n});
    };
    auto call = [&](const char* what, const std::shared_ptr<const ReplanningProblem>& p) {
      EvaluationCounters c;
      long n = 0;
      const double cpu = cpuPerCall([&] {
        RouteEvaluator ev(p);
        keep(ev.evaluate(kCall).reward);
        c = ev.counters();
        ++n;
      });
      rows.push_back({what, path, 1e6 * cpu, static_cast<double>(c.integrator_steps)});
    };
    leg("one leg, calm (paper-10: the fault point to waypoint 4)", calm);
    leg("one leg, the preset's 3 m/s wind", windy);
    leg("one leg, a sample with gusts and process noise", noisy.problem(0));
    call("an uncached replanning call (4, 8, 5, home), calm", calm);
    call("an uncached replanning call (4, 8, 5, home), the preset's wind", windy);
  }
  // The floor of any integrator of these dynamics: the right-hand side alone.
  const auto p = pathProblem(still, false);
  FlightDynamics f(*p->model);
  const LegPlan plan = p->makeSimulator()->planLeg(p->start, p->waypoint(kLegTarget));
  f.setSegment(plan.segments.back(), p->start.drive, 0.0);
  auto y = p->start.toArray();
  std::array<double, kStateSize> dy{};
  const double cpu = cpuPerCall([&] {
    for (int i = 0; i < 1000; ++i) {
      f.derivatives(0.0, y.data(), dy.data());
      y[kQb] -= 1e-9 * dy[kQb];
    }
  });
  rows.push_back({"baseline: 1000 evaluations of the right-hand side", "-", 1e6 * cpu, 0.0});
  return rows;
}

void writeSampleCosts(const std::vector<SampleCostRow>& rows, std::ostream& md) {
  md << "## A sample's cost (Monte Carlo of paper-10's route 4, 8, 9, 7, home on " << kSamples
     << " samples, one thread)\n\n"
     << "| sample | path | us per sample (CPU) | x calm | failures | mean SoC at the end | mean hottest "
        "motor C |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const SampleCostRow& r : rows)
    md << "| " << r.sample << " | " << r.path << " | " << tableNumber(r.us_per_sample) << " | "
       << fixedNumber(r.vs_calm, 2) << " | " << r.failures << " / " << r.samples << " | "
       << fixedNumber(r.soc_end_mean, 5) << " | " << fixedNumber(r.max_motor_temp_mean_c, 3) << " |\n";
  md << "\n";
}

void writeLegCosts(const std::vector<LegCostRow>& rows, std::ostream& md) {
  md << "## The simulator\n\n| what | path | us (CPU) | integrator steps |\n|---|---|---|---|\n";
  for (const LegCostRow& r : rows)
    md << "| " << r.what << " | " << r.path << " | " << tableNumber(r.us) << " | " << tableNumber(r.steps)
       << " |\n";
  md << "\n";
}

void writeCostsCsv(const std::vector<SampleCostRow>& samples, const std::vector<LegCostRow>& legs,
                   std::ostream& csv) {
  csv << "table,what,path,us,vs_calm,failures,samples,soc_end_mean,max_motor_temp_mean_c,steps\n";
  for (const SampleCostRow& r : samples)
    csv << "sample,\"" << r.sample << "\"," << r.path << ',' << shortestNumber(r.us_per_sample) << ','
        << shortestNumber(r.vs_calm) << ',' << r.failures << ',' << r.samples << ','
        << shortestNumber(r.soc_end_mean) << ',' << shortestNumber(r.max_motor_temp_mean_c) << ",\n";
  for (const LegCostRow& r : legs)
    csv << "simulator,\"" << r.what << "\"," << r.path << ',' << shortestNumber(r.us) << ",,,,,,"
        << shortestNumber(r.steps) << '\n';
}

}  // namespace pdm::cli
