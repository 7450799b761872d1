// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs one battery fit (core/identification/cell_fit.h) off the GUI thread, on a QThread of its own, with
// progress (iteration, RMSE, simulations) and cancel: cancel() stops the fit's WorkControl
// (parallel/work_control.h), and the fit returns the best point so far. progress() and finished() arrive on
// the GUI thread. Owns its thread; lives on, and is used from, the GUI thread only. What the fit's thread
// hands over (its progress reports, the outcome) crosses in mutex-guarded slots that ThreadSanitizer sees,
// not in the captures of a queued functor (docs/hardening.md).
#include <QObject>
#include <QString>
#include <QThread>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "identification/cell_fit.h"

namespace pdm::station {

class BatteryFitRunner : public QObject {
  Q_OBJECT

 public:
  explicit BatteryFitRunner(QObject* parent = nullptr);
  ~BatteryFitRunner() override;  // cancels a running fit and waits for it

  // False (and nothing happens) while a fit runs.
  bool start(std::vector<MeasuredDischarge> discharges, CellFitOptions options);
  [[nodiscard]] bool isRunning() const { return thread_ != nullptr; }
  [[nodiscard]] std::shared_ptr<const CellFitResult> lastResult() const { return last_; }

 public slots:
  void cancel();

 signals:
  void progress(int iteration, double rmse_mv, long simulations);
  void finished();                      // lastResult() holds the outcome (stopped when cancelled)
  void failed(const QString& message);  // the fit could not start (a name, a file without rows above VEOD)

 private:
  // On the GUI thread, queued by the fit's thread after it filled the slots below. Queued by name: the call's
  // event is then made and read inside Qt Core alone. A member-function pointer would have Qt's header
  // template allocate a slot object on the fit's thread and read it on this one, through a lock TSan cannot
  // see; the fit goes on working meanwhile, so TSan loses the allocating stack and reports the hand-over.
  Q_INVOKABLE void deliverProgress();
  Q_INVOKABLE void deliverOutcome();

  std::unique_ptr<QThread> thread_;
  std::mutex handover_;                        // guards the three below
  std::vector<CellFitProgress> progress_;      // the reports not yet delivered, oldest first
  std::shared_ptr<const CellFitResult> done_;  // the outcome (null with error_ when the fit could not start)
  QString error_;
  std::optional<WorkControl> stop_;  // the running fit's
  std::shared_ptr<const CellFitResult> last_;
};

}  // namespace pdm::station
