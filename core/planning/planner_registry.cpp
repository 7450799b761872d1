// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/planner_registry.h"

#include <stdexcept>

#include "pdm/error.h"
#include "planning/alns_planner.h"
#include "planning/backtracking_planner.h"
#include "planning/beam_search_planner.h"
#include "planning/exact_planner.h"
#include "planning/particle_filter_planner.h"

namespace pdm {

const PlannerInfo* PlannerRegistry::find(const std::string& name) const {
  for (const PlannerInfo& p : planners_)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> PlannerRegistry::names() const {
  std::vector<std::string> out;
  for (const PlannerInfo& p : planners_) out.push_back(p.name);
  return out;
}

PlannerParams PlannerRegistry::paramsFor(const std::string& name) const {
  const PlannerInfo* p = find(name);
  if (!p) throw ConfigurationError("unknown planner '" + name + "'", "planner");
  return PlannerParams(p->params);
}

std::unique_ptr<Planner> PlannerRegistry::create(const std::string& name, const PlannerParams& params) const {
  const PlannerInfo* p = find(name);
  if (!p) throw ConfigurationError("unknown planner '" + name + "'", "planner");
  return p->make(params);
}

PlannerRegistry makePlannerRegistry() {
  PlannerRegistry r;
  r.add(backtrackingPlannerInfo());
  r.add(safeBacktrackingPlannerInfo());
  r.add(particleFilterPlannerInfo());
  r.add(exactPlannerInfo());
  r.add(beamSearchPlannerInfo());
  r.add(alnsPlannerInfo());
  r.default_planner = "exact";
  return r;
}

}  // namespace pdm
