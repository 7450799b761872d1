// SPDX-License-Identifier: GPL-3.0-or-later
#include "battery_fit_runner.h"

#include <QMetaObject>

namespace pdm::station {

BatteryFitRunner::BatteryFitRunner(QObject* parent) : QObject(parent) {}

BatteryFitRunner::~BatteryFitRunner() {
  cancel();
  if (thread_) thread_->wait();
}

bool BatteryFitRunner::start(std::vector<MeasuredDischarge> discharges, CellFitOptions options) {
  if (thread_) return false;
  options.control = WorkControl{};  // a token of this run's own: a copy of old options may hold a stopped one
  stop_ = options.control;
  // Progress reaches the GUI through queued calls on this object: dropped if it is gone by then.
  options.progress = [this](const CellFitProgress& p) {
    {
      const std::lock_guard lock(handover_);
      progress_.push_back(p);
    }
    QMetaObject::invokeMethod(this, "deliverProgress", Qt::QueuedConnection);
  };
  thread_.reset(QThread::create([this, d = std::move(discharges), o = std::move(options)] {
    std::shared_ptr<const CellFitResult> result;
    QString error;
    try {
      result = std::make_shared<const CellFitResult>(fitCell(d, o));
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    {
      const std::lock_guard lock(handover_);
      done_ = std::move(result);
      error_ = std::move(error);
    }
    QMetaObject::invokeMethod(this, "deliverOutcome", Qt::QueuedConnection);
  }));
  thread_->start();
  return true;
}

void BatteryFitRunner::cancel() {
  if (stop_) stop_->requestStop();
}

void BatteryFitRunner::deliverProgress() {
  std::vector<CellFitProgress> reports;
  {
    const std::lock_guard lock(handover_);
    reports.swap(progress_);
  }
  for (const CellFitProgress& p : reports) emit progress(p.iteration, p.rmse_mv, p.evaluations);
}

void BatteryFitRunner::deliverOutcome() {
  if (thread_) thread_->wait();
  thread_.reset();
  std::shared_ptr<const CellFitResult> result;
  QString error;
  {
    const std::lock_guard lock(handover_);
    result = std::move(done_);
    error = std::move(error_);
  }
  if (!result) {
    emit failed(error);
    return;
  }
  last_ = std::move(result);
  emit finished();
}

}  // namespace pdm::station
