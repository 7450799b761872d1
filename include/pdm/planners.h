// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The planners the library offers, as data: their names (as `pdm plan --planner`), what they can do, and the
// parameters each declares with type, range, default and help (what `--param NAME=VALUE` and
// PlanRequest::params accept). A GUI or a script builds its forms from it.
#include <string>
#include <vector>

#include "pdm/export.h"

namespace pdm::api {

struct ParameterDescription {
  enum class Type { Int, Double, Bool, Choice };
  std::string name;
  Type type = Type::Int;
  double min = 0.0, max = 0.0;       // Int and Double: the inclusive range
  std::string default_value;         // as text: "10", "0.5", "true", "systematic"
  std::vector<std::string> choices;  // Choice; the first is the default
  std::string help;
};

struct PlannerDescription {
  std::string name;  // bt, bt-safe, pf, exact, beam, alns
  std::string title;
  std::string description;
  bool anytime = true;        // stopped early, it returns its best route so far
  bool deterministic = true;  // the same inputs (and seed) give the same route
  bool exact = false;         // proves optimality when it finishes
  std::vector<ParameterDescription> parameters;
};

// Every planner, in the order of `pdm plan --list-planners`.
[[nodiscard]] PDM_API std::vector<PlannerDescription> planners();
// The planner PlanRequest::planner = "" means (that of `pdm plan` without --planner).
[[nodiscard]] PDM_API std::string defaultPlanner();

}  // namespace pdm::api
