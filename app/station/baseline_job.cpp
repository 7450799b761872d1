// SPDX-License-Identifier: GPL-3.0-or-later
#include "baseline_job.h"

namespace pdm::station {

BaselineJob::BaselineJob(const Scenario& scenario, double dt_s, int uncertain_samples)
    : dt_s_(dt_s), uncertain_samples_(uncertain_samples) {
  const std::lock_guard lock(mutex_);
  scenario_ = scenario;
}

void BaselineJob::run() {
  std::optional<Scenario> scenario;
  {
    const std::lock_guard lock(mutex_);
    scenario.swap(scenario_);
  }
  std::shared_ptr<const MissionBaseline> result;
  if (scenario) result = std::make_shared<const MissionBaseline>(predictBaseline(*scenario, dt_s_, uncertain_samples_));
  const std::lock_guard lock(mutex_);
  result_ = std::move(result);
  done_ = true;
}

bool BaselineJob::done() {
  const std::lock_guard lock(mutex_);
  return done_;
}

std::shared_ptr<const MissionBaseline> BaselineJob::take() {
  const std::lock_guard lock(mutex_);
  return std::move(result_);
}

}  // namespace pdm::station
