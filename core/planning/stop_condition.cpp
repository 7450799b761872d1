// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/stop_condition.h"

#include <algorithm>
#include <utility>

namespace pdm {

StopCondition::StopCondition() : StopCondition(WorkControl{}) {}

StopCondition::StopCondition(WorkControl control) : controls_{std::move(control)} {}

StopCondition StopCondition::after(std::chrono::duration<double> time_limit, NowFunction now) {
  StopCondition s;
  const Clock::time_point start = now ? now() : Clock::now();
  s.deadlines_.push_back({start + std::chrono::duration_cast<Clock::duration>(time_limit), std::move(now)});
  return s;
}

StopCondition StopCondition::maxCalls(long calls) {
  StopCondition s;
  s.max_calls_ = calls;
  return s;
}

StopCondition StopCondition::maxLegs(long legs) {
  StopCondition s;
  s.max_legs_ = legs;
  return s;
}

StopCondition StopCondition::operator|(const StopCondition& other) const {
  StopCondition s = *this;
  s.controls_.insert(s.controls_.end(), other.controls_.begin(), other.controls_.end());
  s.deadlines_.insert(s.deadlines_.end(), other.deadlines_.begin(), other.deadlines_.end());
  auto tighter = [](long a, long b) { return a < 0 ? b : (b < 0 ? a : std::min(a, b)); };
  s.max_calls_ = tighter(max_calls_, other.max_calls_);
  s.max_legs_ = tighter(max_legs_, other.max_legs_);
  return s;
}

void StopCondition::requestStop() const {
  for (const auto& c : controls_) c.requestStop();
}

bool StopCondition::stopRequested() const {
  return std::any_of(controls_.begin(), controls_.end(),
                     [](const WorkControl& c) { return c.stopRequested(); });
}

bool StopCondition::shouldStop(const EvaluationCounters& c) const {
  if (stopRequested()) return true;
  if (max_calls_ >= 0 && c.calls >= max_calls_) return true;
  if (max_legs_ >= 0 && c.legs >= max_legs_) return true;
  return deadlinePassed();
}

StopReason StopCondition::reason(const EvaluationCounters& c) const {
  if (stopRequested()) return StopReason::Requested;
  if (max_calls_ >= 0 && c.calls >= max_calls_) return StopReason::Calls;
  if (max_legs_ >= 0 && c.legs >= max_legs_) return StopReason::Legs;
  if (deadlinePassed()) return StopReason::Time;
  return StopReason::None;
}

bool StopCondition::deadlinePassed() const {
  return std::any_of(deadlines_.begin(), deadlines_.end(), [](const Deadline& d) { return d.passed(); });
}

}  // namespace pdm
