// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The check every planner test makes of a result: the route a planner returns must really earn its reward.
#include <gtest/gtest.h>

#include <memory>

#include "mission/replanning_problem.h"
#include "mission/route_evaluator.h"
#include "planning/plan_result.h"

namespace pdm::test {

inline void expectFlies(const std::shared_ptr<const ReplanningProblem>& problem, const PlanResult& r) {
  ASSERT_TRUE(r.has_solution);
  RouteEvaluator ev(problem);
  const Evaluation e = ev.evaluate(r.best_route);
  EXPECT_TRUE(e.feasible) << failureReasonName(e.failure);
  EXPECT_DOUBLE_EQ(e.reward, r.best_reward);
}

}  // namespace pdm::test
