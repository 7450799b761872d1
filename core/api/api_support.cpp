// SPDX-License-Identifier: GPL-3.0-or-later
#include "api/api_support.h"

#include "parallel/worker_pool.h"
#include "pdm/error.h"

namespace pdm::api {

int threadsOr(int threads) {
  return threads > 0 ? threads : WorkerPool::hardwareThreads();
}

api::PointOfNoReturn publicNoReturn(const pdm::PointOfNoReturn& p) {
  api::PointOfNoReturn out;
  switch (p.kind) {
    case pdm::PointOfNoReturn::Kind::At:
      out.kind = api::PointOfNoReturn::Kind::At;
      break;
    case pdm::PointOfNoReturn::Kind::Always:
      out.kind = api::PointOfNoReturn::Kind::Always;
      break;
    case pdm::PointOfNoReturn::Kind::Never:
      out.kind = api::PointOfNoReturn::Kind::Never;
      break;
  }
  out.t_s = p.t_s;
  out.x_m = p.x_m;
  out.y_m = p.y_m;
  return out;
}

void checkRoute(const pdm::Scenario& scenario, const std::vector<int>& route) {
  for (int id : route)
    if (!scenario.findWaypoint(id))
      throw ConfigurationError(
          "route names waypoint " + std::to_string(id) + ", which the scenario does not define", "route");
  if (route.empty() || route.back() != 1)
    throw ConfigurationError("route must end at home (waypoint 1)", "route");
}

void require(bool ok, const char* field, const std::string& rule) {
  if (!ok) throw ConfigurationError(std::string(field) + " " + rule, field);
}

}  // namespace pdm::api
