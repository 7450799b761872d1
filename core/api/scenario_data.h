// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What a pdm::api::Scenario holds: the internal scenario and, built once on first use and then shared by
// every request on it, its replanning problem (the initial route flown up to the fault). Immutable apart from
// that once-only cache; safe to share between threads.
#include <memory>
#include <mutex>

#include "mission/replanning_problem.h"
#include "mission/scenario.h"
#include "pdm/scenario.h"

namespace pdm::api {

struct ScenarioData {
  explicit ScenarioData(pdm::Scenario s) : scenario(std::move(s)) {}

  pdm::Scenario scenario;

  // The nominal replanning problem of `scenario` (buildReplanningProblem), built by the first caller.
  [[nodiscard]] std::shared_ptr<const ReplanningProblem> problem() const;

 private:
  mutable std::once_flag once_;
  mutable std::shared_ptr<const ReplanningProblem> problem_;
};

}  // namespace pdm::api
