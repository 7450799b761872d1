// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the planner panel asks for when Run is pressed: the planner's registry name, its parameter values as
// text (validated by PlannerParams::set), the stop limits and the chance constraint. A plain value type.
#include <map>
#include <string>

namespace pdm::gui {

struct PlanRequest {
  std::string planner;
  std::map<std::string, std::string> params;
  double time_limit_s = 0.0;  // 0: none
  long max_calls = 0;         // 0: none
  // Risk-aware (the scenario has an uncertainty block and the panel's Risk-aware box is ticked): at most
  // floor(risk K) of K planning samples may fail on the route. 0: deterministic.
  double risk = 0.0;
  int risk_samples = 100;
  bool operator==(const PlanRequest&) const = default;
};

}  // namespace pdm::gui
