// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/op_route_check.h"

#include <algorithm>
#include <cmath>

#include "mission/point_distance.h"

namespace pdm {
namespace {

double legLength(const OpInstance& inst, std::size_t a, std::size_t b) {
  if (inst.distance == DistanceKind::Matrix) return inst.matrix[a * inst.size() + b];
  Waypoint p, q;
  p.x_m = inst.x[a];
  p.y_m = inst.y[a];
  q.x_m = inst.x[b];
  q.y_m = inst.y[b];
  return pointDistance(inst.distance, p, q);
}

}  // namespace

OpRouteCheck checkOpRoute(const OpInstance& inst, const std::vector<int>& route) {
  OpRouteCheck c;
  const std::size_t n = inst.size();
  if (route.empty() || route.back() != inst.end) {
    c.problem = "the route does not end at node " + std::to_string(inst.end);
    return c;
  }
  std::vector<char> seen(n, 0);
  seen[0] = 1;
  c.score = inst.score[0];
  std::size_t at = 0;
  for (std::size_t k = 0; k < route.size(); ++k) {
    const int id = route[k];
    if (id < 1 || static_cast<std::size_t>(id) > n) {
      c.problem = "node " + std::to_string(id) + " is not in the instance";
      return c;
    }
    const auto next = static_cast<std::size_t>(id - 1);
    // Only the end may repeat the start (a cycle), and only as the last node.
    const bool closing = k + 1 == route.size() && next == 0 && inst.end == 1;
    if (seen[next] && !closing) {
      c.problem = "node " + std::to_string(id) + " is visited twice";
      return c;
    }
    c.length += legLength(inst, at, next);
    if (!seen[next]) c.score += inst.score[next];
    seen[next] = 1;
    at = next;
  }
  // The planners accept a rounding allowance of 1e-9 of the budget (planning/kinematic_model.h).
  if (c.length > inst.budget + 1e-9 * std::max(1.0, std::abs(inst.budget))) {
    c.problem =
        "the route is " + std::to_string(c.length) + " long, over the budget " + std::to_string(inst.budget);
    return c;
  }
  c.ok = true;
  return c;
}

}  // namespace pdm
