// SPDX-License-Identifier: GPL-3.0-or-later
// What a point of no return costs (issue 14), reported, never asserted: paper-10's initial route (found
// at its failure, about 70 probes) and the exact planner's route 4, 8, 9, 7, home (Always: every dt of the
// flight probed), each including its unrecorded flight; and the route's flight alone, the ratio's baseline.
#include <benchmark/benchmark.h>

#include "io/scenario_io.h"
#include "mission/mission_flight.h"
#include "mission/route_no_return.h"

namespace pdm {
namespace {

std::shared_ptr<const ReplanningProblem> paper10Problem() {
  static const std::shared_ptr<const ReplanningProblem> problem = [] {
    ScenarioLoadResult r = loadScenarioFile(std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp.json");
    if (!r.ok()) throw std::runtime_error("cannot load paper-10wp");
    return buildReplanningProblem(*r.scenario);
  }();
  return problem;
}

const std::vector<int> kChosen = {4, 8, 9, 7, 1};

void BM_NoReturn_Paper10Initial(benchmark::State& state) {
  const auto problem = paper10Problem();
  long returns = 0;
  for (auto _ : state) returns = pointOfNoReturnOfInitialRoute(*problem).direct_returns;
  state.counters["direct_returns"] = static_cast<double>(returns);
}
BENCHMARK(BM_NoReturn_Paper10Initial)->Unit(benchmark::kMillisecond);

void BM_NoReturn_Paper10Chosen(benchmark::State& state) {
  const auto problem = paper10Problem();
  long returns = 0;
  for (auto _ : state) returns = pointOfNoReturnAfterFault(*problem, kChosen).direct_returns;
  state.counters["direct_returns"] = static_cast<double>(returns);
}
BENCHMARK(BM_NoReturn_Paper10Chosen)->Unit(benchmark::kMillisecond);

void Baseline_NoReturn_Paper10ChosenFlight(benchmark::State& state) {
  const auto problem = paper10Problem();
  for (auto _ : state) {
    auto sim = problem->makeSimulator();
    benchmark::DoNotOptimize(flyRoute(*sim, problem->scenario, problem->start, kChosen));
  }
}
BENCHMARK(Baseline_NoReturn_Paper10ChosenFlight)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pdm
