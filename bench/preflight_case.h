// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The bundled preflight-<range(0)>wp-s1 missions the certificate benchmarks run on, with their best known
// rewards of docs/benchmarks.md (alns, 60 s, every seed of the robustness runs).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "io/scenario_io.h"
#include "mission/replanning_problem.h"

namespace pdm::bench {

// The problem (null after marking the run skipped when it cannot be loaded) and its best known in `best`.
inline std::shared_ptr<const ReplanningProblem> preflightProblem(benchmark::State& state, double& best) {
  const std::string name = "preflight-" + std::to_string(state.range(0)) + "wp-s1";
  ScenarioLoadResult r = loadScenarioFile(std::string(PDM_SOURCE_DIR) + "/scenarios/" + name + ".json");
  if (!r.ok()) {
    state.SkipWithError("cannot load the scenario");
    return nullptr;
  }
  best = state.range(0) == 50 ? 1366.0 : state.range(0) == 100 ? 1866.0 : 1665.0;
  return buildReplanningProblem(*r.scenario);
}

}  // namespace pdm::bench
