// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The object that lives on the planner thread: run() executes one PlanJob there and reports through
// signals, which reach the GUI thread as queued calls. It is the job's ProgressSink: report() is called on
// the planner thread and emits progress(); it asks the planner to stop once a stop was requested.
// Owned by the PlannerRunner; never touched from the GUI thread while a job runs.
#include <QObject>
#include <memory>

#include "core_metatypes.h"
#include "plan_job.h"
#include "planning/progress_sink.h"

namespace pdm::station {

class PlanWorker : public QObject, public ProgressSink {
  Q_OBJECT

 public:
  using QObject::QObject;

  // Planner thread only.
  void run(const PlanJob& job);
  bool report(const ProgressReport& progress) override;

 signals:
  void progress(const pdm::ProgressReport& progress);
  void finished(std::shared_ptr<const pdm::station::PlanOutcome> outcome);

 private:
  StopCondition stop_;
};

}  // namespace pdm::station

Q_DECLARE_METATYPE(std::shared_ptr<const pdm::station::PlanOutcome>)
