// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Keeps the views in step with the mission: the document (waypoints, route, faults) goes to the map, the
// table and the fault panel; a baseline prediction (the initial route flown on with the fault, computed off
// the GUI thread on a thread of its own, coalesced on a short timer) gives the flown track, the fault point and
// row 0 of the candidates, and hands its replanning problem to a plan of the same mission; a plan run
// (PlannerRunner) gives the ranked candidates, the chosen route, and for the selected rows the curves, the
// predicted tracks on the map and (for the chosen one) the leg table; the points of no return come with the
// predictions, and so, under the mission's uncertainty, P(failure), the bands and the failed samples' marks.
// An edit makes the last plan stale: it is cleared. GUI thread only; owns the runner, not the
// document or the views.
#include <QObject>
#include <QTimer>
#include <memory>
#include <optional>
#include <thread>

#include "baseline_job.h"
#include "document.h"
#include "plan_request.h"
#include "planner_runner.h"
#include "route_prediction.h"
#include "station_settings.h"

namespace pdm::gui {
class CandidateList;
class CurvePanel;
class FaultPanel;
class LegTable;
class MapView;
class PlannerPanel;
class UncertaintyPanel;
class WaypointTableModel;
}  // namespace pdm::gui

namespace pdm::station {

class MissionPresenter : public QObject {
  Q_OBJECT

 public:
  struct Views {
    gui::MapView* map = nullptr;
    gui::WaypointTableModel* table = nullptr;
    gui::FaultPanel* faults = nullptr;
    gui::PlannerPanel* planner = nullptr;
    gui::CandidateList* candidates = nullptr;
    gui::CurvePanel* curves = nullptr;
    gui::LegTable* legs = nullptr;
    gui::UncertaintyPanel* uncertainty = nullptr;
  };

  MissionPresenter(Document* doc, const Views& views, QObject* parent = nullptr);
  ~MissionPresenter() override;

  void setCurveDt(double dt_s);
  // Monte-Carlo flights per route under uncertainty (the baseline's and the next plan's).
  void setPredictionSamples(int samples);
  [[nodiscard]] PlannerRunner* runner() { return &runner_; }
  [[nodiscard]] PlanOutcomePtr outcome() const { return outcome_; }
  // The last baseline shown (possibly of an earlier state while a newer one is computed); null before any.
  [[nodiscard]] std::shared_ptr<const MissionBaseline> baseline() const { return baseline_; }

  // Starts a run on the planner thread.
  bool runPlan(const gui::PlanRequest& request);
  // Plans on the calling thread and shows the outcome (the offscreen screenshot mode).
  PlanOutcomePtr planNow(const gui::PlanRequest& request);
  // Computes the baseline on the calling thread now, dropping a pending background one.
  void refreshBaselineNow();
  // The route chosen in the candidate list of the finished plan (ids after the fault, ending at home) and the
  // problem it was planned for; empty / null when there is none (no plan yet, a plan running, nothing chosen).
  [[nodiscard]] std::vector<int> chosenRoute() const;
  [[nodiscard]] std::shared_ptr<const ReplanningProblem> chosenRouteProblem() const;
  // The route prediction of a candidate-list row (0: the initial route), as the baseline or the plan job
  // computed it off the GUI thread; null when there is none.
  [[nodiscard]] const RoutePrediction* predictionFor(int row) const;

 signals:
  void statusMessage(const QString& text);
  void planFinished();
  void chosenRouteChanged();  // chosenRoute() may differ

 private:
  void onDocumentChanged(Document::Change what);
  void startBaseline();
  void onBaselineReady();
  void showBaseline(std::shared_ptr<const MissionBaseline> baseline);
  void applyOutcome(PlanOutcomePtr outcome);
  void onProgress(const pdm::ProgressReport& p);
  void onSelectionChanged(const QList<int>& rows);
  void clearPlan();
  void updateMap();
  void showNoReturn();
  void showLegs();
  [[nodiscard]] PlanJob makeJob(const gui::PlanRequest& request) const;

  Document* doc_;
  Views views_;
  PlannerRunner runner_;
  double curve_dt_s_ = StationSettings{}.curve_dt_s;
  int prediction_samples_ = 200;

  long generation_ = 0;        // counts document changes
  long plan_generation_ = -1;  // the generation the running plan was started at
  long opened_generation_ = 0;  // the generation at which the open mission was opened (or made new)
  QTimer baseline_timer_;
  std::shared_ptr<BaselineJob> baseline_job_;  // the running (or last) background baseline
  std::thread baseline_thread_;                // runs baseline_job_; joined before the next and at the end
  long baseline_generation_ = -1;
  std::shared_ptr<const MissionBaseline> baseline_;

  PlanOutcomePtr outcome_;
  std::vector<int> chosen_route_;
  int chosen_row_ = 0;
  QList<int> selected_rows_;          // of the candidate list, planned routes first
  std::vector<int> live_best_route_;  // best so far while a plan runs
};

}  // namespace pdm::station
