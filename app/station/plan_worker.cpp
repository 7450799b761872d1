// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan_worker.h"

namespace pdm::station {

PlanWorker::~PlanWorker() {
  const std::lock_guard lock(handover_);
  job_.reset();
  outcome_.reset();
  progress_.reset();
}

void PlanWorker::submit(PlanJob job) {
  const std::lock_guard lock(handover_);
  job_ = std::move(job);
}

void PlanWorker::runSubmitted() {
  std::optional<PlanJob> job;
  {
    const std::lock_guard lock(handover_);
    job.swap(job_);
  }
  if (!job) return;
  auto outcome = std::make_shared<const PlanOutcome>(executePlanJob(*job, this));
  {
    const std::lock_guard lock(handover_);
    outcome_ = std::move(outcome);
  }
  emit finished();
}

std::shared_ptr<const PlanOutcome> PlanWorker::takeOutcome() {
  const std::lock_guard lock(handover_);
  return std::move(outcome_);
}

void PlanWorker::report(const ProgressReport& p) {
  bool was_empty = false;
  {
    const std::lock_guard lock(handover_);
    was_empty = !progress_.has_value();
    progress_ = p;
  }
  if (was_empty) emit progressAvailable();
}

std::optional<ProgressReport> PlanWorker::takeProgress() {
  const std::lock_guard lock(handover_);
  std::optional<ProgressReport> p;
  p.swap(progress_);
  return p;
}

}  // namespace pdm::station
