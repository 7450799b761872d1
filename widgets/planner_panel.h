// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Chooses a planner from the registry's data, edits its declared parameters and stop limits, and asks for
// a run (runRequested) or a cancel (cancelRequested); shows the progress a runner reports (calls, legs,
// best reward) and the outcome. Elapsed is its own clock while a run lasts, ticking every kTickMs whether or
// not reports come (a search between reports, the predictions after it). Never runs a planner itself. GUI
// thread only.
#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>
#include <functional>
#include <vector>

#include "core_metatypes.h"
#include "plan_request.h"
#include "planning/plan_result.h"
#include "planning/planner_registry.h"
#include "planning/progress_sink.h"

class QCheckBox;
class QComboBox;
class QScrollArea;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace pdm::gui {

class PlannerParamForm;

class PlannerPanel : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kTickMs = 100;

  explicit PlannerPanel(QWidget* parent = nullptr);

  // Copies the planners' names, titles, descriptions and parameter declarations.
  void setPlanners(const PlannerRegistry& registry);
  [[nodiscard]] QStringList plannerNames() const;
  void setCurrentPlanner(const QString& name);
  [[nodiscard]] QString currentPlanner() const;
  [[nodiscard]] PlanRequest request() const;
  [[nodiscard]] PlannerParamForm* form() const { return form_; }
  [[nodiscard]] bool isRunning() const { return running_; }
  [[nodiscard]] bool isTicking() const { return tick_.isActive(); }
  [[nodiscard]] bool riskAware() const;
  // The clock Elapsed reads, milliseconds since the run started (tests give their own; default: a
  // QElapsedTimer started with the run).
  void setClock(std::function<qint64()> elapsed_ms) { clock_ = std::move(elapsed_ms); }

 public slots:
  void setRunning(bool running);
  void showProgress(const pdm::ProgressReport& progress);
  void showResult(const pdm::PlanResult& result);
  void showMessage(const QString& text);
  // Forgets the last run's figures (the mission they were for has changed).
  void clearResult();
  // What the planner will plan: the whole mission before take-off (no fault), or the rest of it after the
  // fault; shown above the planner choice.
  void setBeforeTakeOff(bool before_take_off);
  // Whether the mission has an uncertainty block (risk-aware planning possible) and whether it plans
  // risk-aware by default (simulation.mode "stochastic", docs/formats.md). When availability or the
  // default changes, or `reset` (another mission was opened), the mission's risk and samples become the
  // fields' values and Risk-aware is ticked exactly when available and by default; otherwise the
  // operator's choice stays. Without uncertainty the box is unticked as well as disabled.
  void setUncertainty(bool available, double risk, int samples, bool risk_aware_default = true,
                      bool reset = false);
  // Shows the running clock in Elapsed (the tick timer calls it).
  void tick();
  void requestRun();

 signals:
  void runRequested(const pdm::gui::PlanRequest& request);
  void cancelRequested();

 private:
  void onPlannerChosen(int index);

  struct Entry {
    QString name, title, description;
    std::vector<ParamSpec> params;
    bool exact = false, anytime = true, deterministic = true;
  };
  std::vector<Entry> planners_;
  bool running_ = false;
  QTimer tick_;
  QElapsedTimer run_timer_;
  std::function<qint64()> clock_;
  bool clock_ran_ = false;  // this panel timed the last run (a background run; planNow is not timed)
  bool risk_default_ = false;

  QLabel* context_;
  QComboBox* planner_;
  QScrollArea* form_scroll_;  // holds form_
  QLabel* description_;
  PlannerParamForm* form_;
  QDoubleSpinBox* time_limit_;
  QSpinBox* max_calls_;
  QCheckBox* risk_aware_;
  QDoubleSpinBox* risk_;
  QSpinBox* risk_samples_;
  bool uncertainty_ = false;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* calls_;
  QLabel* legs_;
  QLabel* best_;
  QLabel* elapsed_;
  QLabel* status_;
};

}  // namespace pdm::gui
