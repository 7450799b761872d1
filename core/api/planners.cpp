// SPDX-License-Identifier: GPL-3.0-or-later
#include "pdm/planners.h"

#include "planning/planner_registry.h"

namespace pdm::api {
namespace {

ParameterDescription::Type typeOf(ParamSpec::Type t) {
  switch (t) {
    case ParamSpec::Type::Int:
      return ParameterDescription::Type::Int;
    case ParamSpec::Type::Double:
      return ParameterDescription::Type::Double;
    case ParamSpec::Type::Bool:
      return ParameterDescription::Type::Bool;
    case ParamSpec::Type::Choice:
      return ParameterDescription::Type::Choice;
  }
  return ParameterDescription::Type::Choice;
}

}  // namespace

std::vector<PlannerDescription> planners() {
  std::vector<PlannerDescription> out;
  const PlannerRegistry registry = makePlannerRegistry();
  for (const PlannerInfo& p : registry.planners()) {
    PlannerDescription d{p.name, p.title, p.description, p.anytime, p.deterministic, p.exact, {}};
    for (const ParamSpec& s : p.params)
      d.parameters.push_back({s.name, typeOf(s.type), s.min, s.max, s.default_value, s.choices, s.help});
    out.push_back(std::move(d));
  }
  return out;
}

std::string defaultPlanner() {
  return makePlannerRegistry().default_planner;
}

}  // namespace pdm::api
