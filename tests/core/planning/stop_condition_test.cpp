// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/stop_condition.h"

#include <gtest/gtest.h>

#include <thread>

namespace pdm {

TEST(StopCondition, BudgetsAndCombination) {
  EvaluationCounters c;
  c.calls = 9;
  c.legs = 100;
  EXPECT_FALSE(StopCondition().shouldStop(c));
  EXPECT_FALSE(StopCondition::maxCalls(10).shouldStop(c));
  c.calls = 10;
  EXPECT_TRUE(StopCondition::maxCalls(10).shouldStop(c));
  EXPECT_FALSE(StopCondition::maxLegs(101).shouldStop(c));
  EXPECT_TRUE((StopCondition::maxLegs(101) | StopCondition::maxCalls(10)).shouldStop(c));
  EXPECT_TRUE((StopCondition::maxLegs(100) | StopCondition()).shouldStop(c));
}

TEST(StopCondition, DeadlinePasses) {
  const StopCondition s = StopCondition::after(std::chrono::milliseconds(20));
  EXPECT_FALSE(s.shouldStop({}));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_TRUE(s.shouldStop({}));
}

TEST(StopCondition, CopiesShareTheStopRequest) {
  const StopCondition original;
  const StopCondition copy = original;
  const StopCondition combined = StopCondition::maxCalls(1000) | original;
  std::thread([&] { copy.requestStop(); }).join();
  EXPECT_TRUE(original.stopRequested());
  EXPECT_TRUE(combined.shouldStop({}));
  EXPECT_FALSE(StopCondition().stopRequested());   // a new condition has its own flag
}

}  // namespace pdm
