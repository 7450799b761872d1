// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Battery tab (docs/battery.md, docs/station.md): measured discharges loaded and fitted off the GUI
// thread (progress, cancel), measured against fitted curves with their residuals and the fitted names with
// their standard errors; a capacity history and its aging forecast with the 5-95 % band; and the pack's
// health (capacity fraction, resistance factor) filled from the forecast or the fit and set into the
// mission's battery_health as one undo step, which every prediction and planner then flies. GUI thread
// only; borrows the document.
#include <QString>
#include <QStringList>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "document.h"
#include "identification/aging_forecast.h"
#include "identification/capacity_history.h"
#include "identification/cell_fit.h"

class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace pdm::gui {
class TimeSeriesPlot;
}

namespace pdm::station {

class BatteryFitRunner;
class PackHealthPanel;

class BatteryPage : public QWidget {
  Q_OBJECT

 public:
  explicit BatteryPage(Document* doc, QWidget* parent = nullptr);
  ~BatteryPage() override;

  void setInteractive(bool interactive) { interactive_ = interactive; }
  [[nodiscard]] BatteryFitRunner* runner() const { return runner_.get(); }
  [[nodiscard]] std::shared_ptr<const CellFitResult> fit() const { return fit_; }
  [[nodiscard]] const std::optional<AgingForecast>& forecast() const { return forecast_; }
  [[nodiscard]] gui::TimeSeriesPlot* voltagePlot() const { return voltage_plot_; }
  [[nodiscard]] gui::TimeSeriesPlot* residualPlot() const { return residual_plot_; }
  [[nodiscard]] gui::TimeSeriesPlot* fadePlot() const { return fade_plot_; }
  [[nodiscard]] QTableWidget* resultTable() const { return results_; }
  [[nodiscard]] double capacityFraction() const;
  [[nodiscard]] double resistanceFactor() const;

 public slots:
  bool loadDischarges(const QStringList& paths = {});  // empty: asks
  bool startFit();
  void cancelFit();
  // Fits on this thread (the offscreen screenshot): as startFit, then waits for the result.
  bool fitNow();
  bool saveCell(const QString& path = {});     // empty: asks; then cellSaved(path)
  bool loadHistory(const QString& path = {});  // empty: asks
  bool runForecast();
  void setHealthFields(double capacity_fraction, double resistance_factor);
  void setTrainCycles(int cycles);
  bool healthFromForecast();  // capacity at the pack's cycle over the history's first
  bool healthFromFit();       // the fitted cell against the vehicle's fitted cell
  bool applyHealth();         // one undo step: the mission's battery_health
  bool clearHealth();

 signals:
  void message(const QString& text);
  void fitFinished();
  void cellSaved(const QString& path);

 private:
  QWidget* buildControls();
  QGroupBox* buildAgingGroup(QWidget* panel);
  void onFitDone();
  void showFit();
  void showForecast();

  Document* doc_;
  std::unique_ptr<BatteryFitRunner> runner_;
  std::vector<MeasuredDischarge> discharges_;
  std::shared_ptr<const CellFitResult> fit_;
  std::optional<CapacityHistory> history_;
  std::optional<AgingForecast> forecast_;
  bool interactive_ = true;
  bool train_chosen_ = false;  // else a loaded history trains on all its rows

  QListWidget* files_ = nullptr;
  QPushButton* fit_button_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QTableWidget* results_ = nullptr;
  QLabel* fit_summary_ = nullptr;
  QLabel* history_label_ = nullptr;
  QSpinBox* train_ = nullptr;
  QDoubleSpinBox* eol_ = nullptr;
  QLabel* forecast_label_ = nullptr;
  PackHealthPanel* health_ = nullptr;
  gui::TimeSeriesPlot* voltage_plot_ = nullptr;
  gui::TimeSeriesPlot* residual_plot_ = nullptr;
  gui::TimeSeriesPlot* fade_plot_ = nullptr;
};

}  // namespace pdm::station
