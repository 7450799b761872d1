// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One background baseline prediction (route_prediction.h predictBaseline): the inputs and the result cross
// between the GUI thread and the presenter's baseline thread through this mutex-guarded object, which
// ThreadSanitizer can see .
// Shared by the presenter and the task; any thread.
#include <memory>
#include <mutex>
#include <optional>

#include "route_prediction.h"

namespace pdm::station {

class BaselineJob {
 public:
  BaselineJob(const Scenario& scenario, double dt_s, int uncertain_samples);
  // Pool thread: computes the baseline from the inputs and keeps it.
  void run();
  // Any thread, after run(): the result (null before, or when taken).
  [[nodiscard]] std::shared_ptr<const MissionBaseline> take();
  // Any thread: run() has finished.
  [[nodiscard]] bool done();

 private:
  std::mutex mutex_;
  std::optional<Scenario> scenario_;  // guarded by mutex_
  double dt_s_;
  int uncertain_samples_;
  std::shared_ptr<const MissionBaseline> result_;  // guarded by mutex_
  bool done_ = false;                              // guarded by mutex_
};

}  // namespace pdm::station
