// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs one battery fit (core/identification/cell_fit.h) off the GUI thread, on a QThread of its own, with
// progress (iteration, RMSE, simulations) and cancel: cancel() stops the fit's WorkControl
// (parallel/work_control.h), and the fit returns the best point so far. progress() and finished() arrive on
// the GUI thread. Owns its thread; lives on, and is used from, the GUI thread only.
#include <QObject>
#include <QString>
#include <QThread>
#include <memory>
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
  void onThreadDone(std::shared_ptr<const CellFitResult> result, const QString& error);

  std::unique_ptr<QThread> thread_;
  std::optional<WorkControl> stop_;  // the running fit's
  std::shared_ptr<const CellFitResult> last_;
};

}  // namespace pdm::station
