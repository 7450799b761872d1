// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// When a planner must stop (docs/planning.md): a deadline, a budget of simulator calls or of legs
// integrated, and an external stop request. A deadline reads a clock that tests may replace, so that no
// test's verdict depends on the machine's speed. A cheap copyable value; the stop request is a WorkControl's
// token (parallel/work_control.h, the one cancel of planners and predictors) that copies share, so
// requestStop() from any thread (a Cancel button) stops every planner holding a copy, and a predictor given
// control() stops with them. Combine with `|`.
#include <chrono>
#include <functional>
#include <memory>
#include <vector>

#include "mission/route_evaluator.h"
#include "parallel/work_control.h"

namespace pdm {

// Which condition holds (the first of: a stop request, the call budget, the leg budget, the deadline).
enum class StopReason { None, Requested, Calls, Legs, Time };

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;
  // Reads the time a deadline is measured against; empty means Clock::now.
  using NowFunction = std::function<Clock::time_point()>;

  StopCondition();  // never stops on its own; requestStop() still works (a fresh token)
  // Stops when `control` is asked to stop (and never on its own).
  explicit StopCondition(WorkControl control);

  static StopCondition after(std::chrono::duration<double> time_limit, NowFunction now = {});
  static StopCondition maxCalls(long calls);
  static StopCondition maxLegs(long legs);

  // Stops when either does.
  [[nodiscard]] StopCondition operator|(const StopCondition& other) const;

  // The token of this condition (the first one's after `|`): hand it to work that should stop with it.
  [[nodiscard]] const WorkControl& control() const { return controls_.front(); }

  void requestStop() const;
  [[nodiscard]] bool stopRequested() const;
  // True when any condition holds for these counters (now, for the deadline).
  [[nodiscard]] bool shouldStop(const EvaluationCounters& counters) const;
  // Which condition holds for these counters; every condition, once it holds, keeps holding, so after a
  // stopped search this says what stopped it.
  [[nodiscard]] StopReason reason(const EvaluationCounters& counters) const;

 private:
  std::vector<WorkControl> controls_;  // never empty
  struct Deadline {
    Clock::time_point at;
    NowFunction now;  // empty: Clock::now
    [[nodiscard]] bool passed() const { return (now ? now() : Clock::now()) >= at; }
  };
  [[nodiscard]] bool deadlinePassed() const;

  std::vector<Deadline> deadlines_;
  long max_calls_ = -1;
  long max_legs_ = -1;
};

}  // namespace pdm
