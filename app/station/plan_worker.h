// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The object that lives on the planner thread: runSubmitted() executes the job submit() left there and
// reports through signals, which reach the GUI thread as queued calls. The job and its outcome cross the
// threads through mutex-guarded slots (submit / runSubmitted, finished / takeOutcome): the posted-event
// queue orders them too, but with a lock ThreadSanitizer cannot see, so the hand-over is made visible here.
// It is the job's ProgressSink: report() is called on the planner thread, keeps the latest report in a
// mutex-guarded slot and emits progressAvailable() when the slot was empty (the GUI takes the latest with
// takeProgress(), so a fast planner never floods the event queue); the job's StopCondition is how it is
// cancelled. Owned by the PlannerRunner.
#include <QObject>
#include <memory>
#include <mutex>
#include <optional>

#include "core_metatypes.h"
#include "plan_job.h"
#include "planning/progress_sink.h"

namespace pdm::station {

class PlanWorker : public QObject, public ProgressSink {
  Q_OBJECT

 public:
  using QObject::QObject;
  // Destroyed on the planner thread when it finishes (deleteLater): it takes the hand-over lock, since the
  // GUI thread last wrote the slots under it.
  ~PlanWorker() override;

  // Any thread: leaves the job for the next runSubmitted().
  void submit(PlanJob job);
  // Planner thread only: runs the submitted job, if any.
  void runSubmitted();
  void report(const ProgressReport& progress) override;
  // Any thread, after finished(): the outcome of the last job (null when taken already).
  [[nodiscard]] std::shared_ptr<const PlanOutcome> takeOutcome();
  // Any thread, after progressAvailable(): the latest report not yet taken.
  [[nodiscard]] std::optional<ProgressReport> takeProgress();

 signals:
  void progressAvailable();
  void finished();

 private:
  std::mutex handover_;
  std::optional<PlanJob> job_;                 // guarded by handover_
  std::shared_ptr<const PlanOutcome> outcome_;  // guarded by handover_
  std::optional<ProgressReport> progress_;      // guarded by handover_
};

}  // namespace pdm::station
