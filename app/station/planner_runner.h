// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs planners off the GUI thread: a PlanWorker on a QThread of its own executes one job at a time.
// start() hands a job over; cancel() calls StopCondition::requestStop() (atomic, returns at once) and the
// planner returns its best route so far with status Stopped. progress() and finished() are emitted on the
// GUI thread. Owns the thread and the worker; lives on, and is used from, the GUI thread only.
#include <QObject>
#include <QThread>
#include <memory>

#include "core_metatypes.h"
#include "plan_job.h"
#include "plan_worker.h"

namespace pdm::station {

using PlanOutcomePtr = std::shared_ptr<const PlanOutcome>;

class PlannerRunner : public QObject {
  Q_OBJECT

 public:
  explicit PlannerRunner(QObject* parent = nullptr);
  ~PlannerRunner() override;  // cancels a running job and waits for the thread

  // False (and nothing happens) while a job runs.
  bool start(PlanJob job);
  [[nodiscard]] bool isRunning() const { return running_; }
  // The outcome of the last finished job (result, problem, predicted trajectories).
  [[nodiscard]] PlanOutcomePtr lastOutcome() const { return last_; }

 public slots:
  void cancel();

 signals:
  void started(const QString& planner);
  void progress(const pdm::ProgressReport& progress);
  void finished(const pdm::PlanResult& result);
  void failed(const QString& message);  // the job could not run (bad parameter, unflyable scenario)

 private:
  void onWorkerFinished();

  QThread thread_;
  PlanWorker* worker_;  // lives on thread_, deleted when the thread finishes
  StopCondition stop_;  // a copy of the running job's: shares its stop flag
  bool running_ = false;
  PlanOutcomePtr last_;
};

}  // namespace pdm::station
