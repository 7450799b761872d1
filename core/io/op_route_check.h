// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A route re-checked against an orienteering instance's own distances (io/op_instance.h), apart from the
// evaluator and the kinematic rung that planned it: the length is summed again from the instance's
// coordinates (or its explicit matrix) with its distance function, and the score from its node scores, so
// a slip anywhere between the file and the planner's answer shows up (`pdm bench op`). Pure function,
// thread-safe.
#include <string>
#include <vector>

#include "io/op_instance.h"

namespace pdm {

struct OpRouteCheck {
  bool ok = false;      // a path 1 -> ... -> end over known nodes, no node twice, within the budget
  double length = 0.0;  // in the instance's distance
  double score = 0.0;   // of every distinct node of the path, the start and the end included
  std::string problem;  // why not ok
};

// `route`: the node ids after the start (node 1), ending at the instance's end (a planner's best_route).
[[nodiscard]] OpRouteCheck checkOpRoute(const OpInstance& instance, const std::vector<int>& route);

}  // namespace pdm
