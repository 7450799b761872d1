// SPDX-License-Identifier: GPL-3.0-or-later
#include "planner_runner.h"

namespace pdm::station {

PlannerRunner::PlannerRunner(QObject* parent) : QObject(parent), worker_(new PlanWorker) {
  gui::registerCoreMetaTypes();
  thread_.setObjectName("planner");
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  // Emitted on the planner thread, delivered here on the GUI thread.
  connect(
      worker_, &PlanWorker::progressAvailable, this,
      [this] {
        if (auto p = worker_->takeProgress()) emit progress(*p);
      },
      Qt::QueuedConnection);
  connect(worker_, &PlanWorker::finished, this, &PlannerRunner::onWorkerFinished, Qt::QueuedConnection);
  thread_.start();
}

PlannerRunner::~PlannerRunner() {
  cancel();
  thread_.quit();
  thread_.wait();
}

bool PlannerRunner::start(PlanJob job) {
  if (running_) return false;
  running_ = true;
  stop_ = job.stop;
  const QString planner = QString::fromStdString(job.planner);
  worker_->submit(std::move(job));
  QMetaObject::invokeMethod(worker_, &PlanWorker::runSubmitted, Qt::QueuedConnection);
  emit started(planner);
  return true;
}

void PlannerRunner::cancel() {
  if (running_) stop_.requestStop();
}

void PlannerRunner::onWorkerFinished() {
  running_ = false;
  if (auto p = worker_->takeProgress()) emit progress(*p);  // the last report, before the result
  last_ = worker_->takeOutcome();
  if (!last_) return;
  if (!last_->ok()) {
    emit failed(QString::fromStdString(last_->error));
    return;
  }
  emit finished(last_->result);
}

}  // namespace pdm::station
