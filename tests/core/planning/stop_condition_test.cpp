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

// The deadline reads an injected clock, so the verdict never depends on how fast the machine is.
TEST(StopCondition, DeadlinePassesOnItsClock) {
  auto now = std::make_shared<StopCondition::Clock::time_point>();
  const StopCondition::NowFunction clock = [now] { return *now; };
  const StopCondition s = StopCondition::after(std::chrono::milliseconds(20), clock);
  EXPECT_FALSE(s.shouldStop({}));
  *now += std::chrono::milliseconds(19);
  EXPECT_FALSE(s.shouldStop({}));
  EXPECT_EQ(s.reason({}), StopReason::None);
  *now += std::chrono::milliseconds(1);
  EXPECT_TRUE(s.shouldStop({}));
  EXPECT_EQ(s.reason({}), StopReason::Time);
}

TEST(StopCondition, TheEarlierOfTwoDeadlinesStops) {
  auto now = std::make_shared<StopCondition::Clock::time_point>();
  const StopCondition::NowFunction clock = [now] { return *now; };
  const StopCondition s = StopCondition::after(std::chrono::seconds(5), clock) |
                          StopCondition::after(std::chrono::seconds(2), clock) | StopCondition::maxCalls(10);
  *now += std::chrono::seconds(1);
  EXPECT_FALSE(s.shouldStop({}));
  *now += std::chrono::seconds(1);
  EXPECT_EQ(s.reason({}), StopReason::Time);
  EvaluationCounters c;
  c.calls = 10;
  EXPECT_EQ(s.reason(c), StopReason::Calls);  // the budget is named before the deadline
}

TEST(StopCondition, CopiesShareTheStopRequest) {
  const StopCondition original;
  const StopCondition copy = original;
  const StopCondition combined = StopCondition::maxCalls(1000) | original;
  std::thread([&] { copy.requestStop(); }).join();
  EXPECT_TRUE(original.stopRequested());
  EXPECT_TRUE(combined.shouldStop({}));
  EXPECT_FALSE(StopCondition().stopRequested());  // a new condition has its own flag
}

}  // namespace pdm
