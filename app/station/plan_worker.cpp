// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan_worker.h"

namespace pdm::station {

void PlanWorker::run(const PlanJob& job) {
  stop_ = job.stop;
  auto outcome = std::make_shared<PlanOutcome>(executePlanJob(job, this));
  emit finished(std::move(outcome));
}

bool PlanWorker::report(const ProgressReport& p) {
  emit progress(p);
  return !stop_.stopRequested();
}

}  // namespace pdm::station
