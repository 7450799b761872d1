// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission_presenter.h"

#include "fence_scene.h"

#include <chrono>

#include "candidate_list.h"
#include "curve_panel.h"
#include "fault_panel.h"
#include "io/number_text.h"
#include "leg_table.h"
#include "map_tracks.h"
#include "map_view.h"
#include "planner_panel.h"
#include "route_palette.h"
#include "uncertainty_panel.h"
#include "waypoint_table_model.h"

namespace pdm::station {
namespace {

constexpr int kBaselineDelayMs = 150;    // coalesces a burst of edits into one prediction
constexpr std::size_t kRoutesOnMap = 6;  // ranked candidates drawn besides the chosen one

// The tool tip of a point of no return at a risk level: how it was found, and the deterministic one.
QString noReturnNote(const RoutePrediction& p) {
  const UncertainPrediction& u = *p.uncertain;
  QString deterministic;
  switch (p.no_return.kind) {
    case PointOfNoReturn::Kind::At: deterministic = QObject::tr("%1 s").arg(p.no_return.t_s, 0, 'f', 0); break;
    case PointOfNoReturn::Kind::Always: deterministic = QObject::tr("always"); break;
    case PointOfNoReturn::Kind::Never: deterministic = QObject::tr("never"); break;
  }
  return QObject::tr("Under uncertainty, at risk %1: a direct return started then gets home on all but %2 of %3 "
                     "samples (deterministic: %4)")
      .arg(u.risk, 0, 'g', 3)
      .arg(UncertaintySettings::allowedFailures(u.risk, u.no_return_samples))
      .arg(u.no_return_samples)
      .arg(deterministic);
}

}  // namespace

MissionPresenter::MissionPresenter(Document* doc, const Views& views, QObject* parent)
    : QObject(parent), doc_(doc), views_(views) {
  baseline_timer_.setSingleShot(true);
  baseline_timer_.setInterval(kBaselineDelayMs);
  connect(&baseline_timer_, &QTimer::timeout, this, &MissionPresenter::startBaseline);
  connect(doc_, &Document::changed, this, &MissionPresenter::onDocumentChanged);

  connect(&runner_, &PlannerRunner::started, this, [this] {
    if (views_.planner) views_.planner->setRunning(true);
    emit statusMessage(tr("Planning..."));
  });
  connect(&runner_, &PlannerRunner::progress, this, &MissionPresenter::onProgress);
  connect(&runner_, &PlannerRunner::finished, this, [this] { applyOutcome(runner_.lastOutcome()); });
  connect(&runner_, &PlannerRunner::failed, this, [this](const QString& message) {
    if (views_.planner) {
      views_.planner->setRunning(false);
      views_.planner->showMessage(tr("Not run: %1").arg(message));
    }
    emit statusMessage(tr("The planner could not run: %1").arg(message));
  });
  if (views_.planner) {
    connect(views_.planner, &gui::PlannerPanel::runRequested, this, &MissionPresenter::runPlan);
    connect(views_.planner, &gui::PlannerPanel::cancelRequested, &runner_, &PlannerRunner::cancel);
  }
  if (views_.candidates)
    connect(views_.candidates, &gui::CandidateList::selectionChanged, this,
            &MissionPresenter::onSelectionChanged);
  if (views_.curves) views_.curves->setMotorTempLimit(doc_->scenario().vehicle.motor_temp_limit_c);
  if (views_.uncertainty) {
    prediction_samples_ = views_.uncertainty->predictionSamples();
    connect(views_.uncertainty, &gui::UncertaintyPanel::predictionSamplesChanged, this,
            &MissionPresenter::setPredictionSamples);
  }
}

MissionPresenter::~MissionPresenter() {
  runner_.cancel();
  if (baseline_thread_.joinable()) baseline_thread_.join();
}

void MissionPresenter::setCurveDt(double dt_s) {
  if (dt_s == curve_dt_s_) return;
  curve_dt_s_ = dt_s;
  baseline_timer_.start();
}

void MissionPresenter::setPredictionSamples(int samples) {
  if (samples == prediction_samples_) return;
  prediction_samples_ = samples;
  if (doc_->scenario().uncertainty) baseline_timer_.start();
}

bool MissionPresenter::runPlan(const gui::PlanRequest& request) {
  if (runner_.isRunning()) return false;
  plan_generation_ = generation_;
  live_best_route_.clear();
  return runner_.start(makeJob(request));
}

PlanOutcomePtr MissionPresenter::planNow(const gui::PlanRequest& request) {
  plan_generation_ = generation_;
  auto outcome = std::make_shared<const PlanOutcome>(executePlanJob(makeJob(request), nullptr));
  applyOutcome(outcome);
  return outcome;
}

void MissionPresenter::refreshBaselineNow() {
  baseline_timer_.stop();
  baseline_generation_ = generation_;
  showBaseline(std::make_shared<const MissionBaseline>(
      predictBaseline(doc_->scenario(), curve_dt_s_, prediction_samples_)));
}

const RoutePrediction* MissionPresenter::predictionFor(int row) const {
  if (row == gui::kInitialRouteRow) {
    if (outcome_ && outcome_->problem) return outcome_->problem->model ? &outcome_->initial : nullptr;
    return baseline_ && baseline_->problem ? &baseline_->initial : nullptr;
  }
  // The plan job predicted every ranked row on the planner thread: nothing is simulated here.
  if (!outcome_ || !outcome_->problem || row < 1 || row > static_cast<int>(outcome_->candidates.size()))
    return nullptr;
  return &outcome_->candidates[static_cast<std::size_t>(row - 1)];
}

void MissionPresenter::onDocumentChanged(Document::Change what) {
  ++generation_;
  const bool plan_stale_now = outcome_ || runner_.isRunning();
  if (what == Document::Change::All) opened_generation_ = generation_;
  const Scenario& s = doc_->scenario();
  if (views_.table) {
    views_.table->setVehicle(s.vehicle, s.home.alt_amsl_m);
    views_.table->setWaypoints(s.waypoints);
  }
  if (views_.faults) {
    views_.faults->setVehicle(QString::fromStdString(s.vehicle.name), s.vehicle.eta_m_nominal);
    views_.faults->setInitialRoute(s.initial_route);
    views_.faults->setFaults(s.faults);
  }
  if (views_.curves) views_.curves->setMotorTempLimit(s.vehicle.motor_temp_limit_c);
  if (views_.uncertainty) views_.uncertainty->setScenario(s);
  const UncertaintySettings u = s.uncertainty.value_or(UncertaintySettings{});
  if (views_.planner)
    views_.planner->setUncertainty(s.uncertainty.has_value(), u.risk, u.samples,
                                   s.simulation.mode == SimulationMode::Stochastic,
                                   what == Document::Change::All);
  if (views_.candidates) views_.candidates->setUncertaintyColumnsVisible(s.uncertainty.has_value());
  if (plan_stale_now) clearPlan();
  // An edit makes the last plan stale and says so; another mission (open, new, recover) has none yet.
  if (views_.planner && (plan_stale_now || what == Document::Change::All)) {
    views_.planner->clearResult();
    views_.planner->showMessage(
        what == Document::Change::All ? QString() : tr("The mission changed: run the planner again."));
  }
  updateMap();
  if (what == Document::Change::All && views_.map) views_.map->fitToMission();
  baseline_timer_.start();
}

void MissionPresenter::startBaseline() {
  if (baseline_job_ && !baseline_job_->done()) {
    baseline_timer_.start();  // one prediction at a time; try again shortly
    return;
  }
  baseline_generation_ = generation_;
  if (baseline_thread_.joinable()) baseline_thread_.join();  // finished: done() said so
  baseline_job_ = std::make_shared<BaselineJob>(doc_->scenario(), curve_dt_s_, prediction_samples_);
  // A thread of our own (its start orders the hand-over for ThreadSanitizer; QtConcurrent's does not), which
  // tells the GUI thread when it is done.
  baseline_thread_ = std::thread([this, job = baseline_job_] {
    job->run();
    QMetaObject::invokeMethod(this, &MissionPresenter::onBaselineReady, Qt::QueuedConnection);
  });
}

void MissionPresenter::onBaselineReady() {
  auto baseline = baseline_job_ ? baseline_job_->take() : nullptr;
  if (!baseline) return;
  if (baseline_generation_ != generation_) return;  // the mission changed meanwhile: a newer one follows
  showBaseline(std::move(baseline));
}

void MissionPresenter::showBaseline(std::shared_ptr<const MissionBaseline> baseline) {
  baseline_ = std::move(baseline);
  if (!baseline_->error.empty())
    emit statusMessage(tr("The mission cannot be flown: %1").arg(QString::fromStdString(baseline_->error)));
  if (!outcome_ && views_.candidates) {
    std::optional<Candidate> initial;
    if (baseline_->problem) initial = baseline_->initial.summary;
    views_.candidates->setCandidates(initial, {});
    views_.candidates->setPhysicsColumnsVisible(!doc_->scenario().kinematic);
    if (!baseline_->error.empty()) views_.candidates->setInitialUnavailable(tr("cannot be flown"));
    showNoReturn();
    views_.candidates->selectRows({gui::kInitialRouteRow});
  }
  updateMap();
}

void MissionPresenter::showNoReturn() {
  if (!views_.candidates) return;
  for (int row = 0; row < views_.candidates->rowCount(); ++row)
    if (const RoutePrediction* p = predictionFor(row); p && p->flown()) {
      if (p->uncertain && p->uncertain->no_return_at_risk)
        views_.candidates->setNoReturn(row, *p->uncertain->no_return_at_risk, noReturnNote(*p));
      else
        views_.candidates->setNoReturn(row, p->no_return, rallyNoReturnNote(*p));
      if (p->uncertain)
        views_.candidates->setFailureProbability(row, p->uncertain->summary.p_failure,
                                                 p->uncertain->summary.p_failure_upper, p->uncertain->summary.samples);
      else
        views_.candidates->setFailureProbability(row, std::nullopt, std::nullopt, 0);
    }
}

void MissionPresenter::showLegs() {
  if (!views_.legs) return;
  // The chosen route's legs; the initial route's when it is the only one selected.
  const int row =
      !chosen_route_.empty() ? chosen_row_ : (selected_rows_.isEmpty() ? -1 : selected_rows_.front());
  const RoutePrediction* p = row >= 0 ? predictionFor(row) : nullptr;
  if (p && !p->flown()) {
    views_.legs->clear(tr("A kinematic scenario is planned, not flown: its routes have no legs to show"));
    return;
  }
  if (!p) {
    views_.legs->clear();
    return;
  }
  const QString name = row == gui::kInitialRouteRow ? tr("initial route") : QStringLiteral("#%1").arg(row);
  const QString route = QString::fromStdString(idListText(p->summary.route, " → "));
  views_.legs->setLegs(tr("%1 · %2").arg(name, route), gui::routeColor(row), p->legs);
}

void MissionPresenter::applyOutcome(PlanOutcomePtr outcome) {
  if (views_.planner) views_.planner->setRunning(false);
  if (!outcome) return;
  if (!outcome->ok()) {
    if (views_.planner)
      views_.planner->showMessage(tr("Not run: %1").arg(QString::fromStdString(outcome->error)));
    return;
  }
  if (plan_generation_ != generation_) {
    // A plan of a mission that was closed since says nothing about the one open now.
    if (views_.planner && plan_generation_ >= opened_generation_)
      views_.planner->showMessage(tr("The mission changed while planning: result discarded."));
    return;
  }
  outcome_ = std::move(outcome);
  live_best_route_.clear();
  const PlanResult& r = outcome_->result;
  if (views_.planner) views_.planner->showResult(r);
  if (views_.candidates) {
    // A kinematic scenario's plan has no initial route to fly (docs/planning.md section 12).
    const bool flies = outcome_->problem && outcome_->problem->model;
    const std::optional<Candidate> initial =
        flies ? std::optional<Candidate>(outcome_->initial.summary) : std::nullopt;
    views_.candidates->setCandidates(initial, r.candidates, r.tie_rule, QString::fromStdString(r.planner));
    views_.candidates->setPhysicsColumnsVisible(flies);
    if (!flies) views_.candidates->setInitialUnavailable(tr("cannot be flown"));
    showNoReturn();
    views_.candidates->selectRows({r.candidates.empty() ? gui::kInitialRouteRow : 1});
  }
  emit statusMessage(r.has_solution ? tr("%1: %2, best reward %3")
                                          .arg(QString::fromStdString(r.planner),
                                               QString::fromUtf8(planStatusName(r.status).data()))
                                          .arg(r.best_reward, 0, 'g', 6)
                                    : tr("%1: no route gets home").arg(QString::fromStdString(r.planner)));
  emit planFinished();
}

void MissionPresenter::onProgress(const pdm::ProgressReport& p) {
  if (views_.planner) views_.planner->showProgress(p);
  if (p.has_solution && p.best_route != live_best_route_) {
    live_best_route_ = p.best_route;
    updateMap();
  }
}

void MissionPresenter::onSelectionChanged(const QList<int>& rows) {
  chosen_route_.clear();
  chosen_row_ = 0;
  std::vector<gui::CurveSet> curves;
  // Planned routes first (the first one's arrivals mark the plots), the initial route last.
  QList<int> ordered = rows;
  if (ordered.removeAll(gui::kInitialRouteRow) > 0) ordered.append(gui::kInitialRouteRow);
  selected_rows_ = ordered;
  for (int row : ordered) {
    const RoutePrediction* p = predictionFor(row);
    if (!p) continue;
    if (row != gui::kInitialRouteRow && chosen_route_.empty()) {
      chosen_route_ = p->summary.route;
      chosen_row_ = row;
    }
    // The bands share the prediction's lifetime (aliasing: no copy of the curves).
    if (!p->flown()) continue;  // no curves for a kinematic scenario's row
    std::shared_ptr<const BandedCurves> bands;
    if (p->uncertain) bands = std::shared_ptr<const BandedCurves>(p->uncertain, &p->uncertain->curves);
    curves.push_back({row == gui::kInitialRouteRow ? tr("initial") : QStringLiteral("#%1").arg(row),
                      gui::routeColor(row), p->trajectory, bands});
  }
  if (views_.curves) views_.curves->setCurves(curves);
  showLegs();
  updateMap();
}

void MissionPresenter::clearPlan() {
  runner_.cancel();
  outcome_.reset();
  chosen_route_.clear();
  selected_rows_.clear();
  live_best_route_.clear();
  if (views_.candidates) views_.candidates->clear();
  if (views_.curves) views_.curves->clear();
  if (views_.legs) views_.legs->clear();
}

void MissionPresenter::updateMap() {
  if (!views_.map) return;
  gui::MapScene scene;
  const Scenario& s = doc_->scenario();
  scene.waypoints = s.waypoints;
  scene.initial_route = s.initial_route;
  scene.home = s.home;
  scene.geofence = s.geofence;
  scene.rally_points = s.rally_points;
  scene.altitudes = !s.kinematic;
  const ReplanningProblem* problem = baseline_ && baseline_->problem ? baseline_->problem.get() : nullptr;
  if (outcome_ && outcome_->problem) problem = outcome_->problem.get();
  if (problem && problem->fault_occurred) {
    for (const TrajectorySample& t : problem->pre_fault.samples) scene.flown_track << QPointF(t.x_m, t.y_m);
    scene.fault_point = QPointF(problem->start.x_m, problem->start.y_m);
    scene.visited = problem->start.visited;
  }
  // The predictions of the selected rows: of this plan, or of the baseline before one.
  if (problem)
    for (int row : selected_rows_)
      if (const RoutePrediction* p = predictionFor(row); p && p->flown())
        scene.tracks.push_back(predictedTrack(*p, problem->start.t_s, gui::routeColor(row),
                                              row != gui::kInitialRouteRow && row == chosen_row_));
  if (outcome_) {
    const auto& ranked = outcome_->result.candidates;
    for (std::size_t i = 0; i < std::min(ranked.size(), kRoutesOnMap); ++i)
      scene.candidate_routes.push_back(ranked[i].route);
    std::vector<std::vector<int>> routes;
    for (const Candidate& c : ranked) routes.push_back(c.route);
    addFenceDetails(scene, routes, outcome_->candidates, chosen_row_ - 1);
    scene.chosen_route = chosen_route_;
    scene.chosen_color = gui::routeColor(chosen_row_);
  } else if (!live_best_route_.empty()) {
    scene.chosen_route = live_best_route_;
    scene.chosen_color = gui::routeColor(1);
  }
  views_.map->setScene(scene);
  // With no fault the plan is of the whole mission from take-off (paper Section 5: an empty fault set).
  const bool before_take_off = problem && !problem->fault_occurred;
  if (views_.planner) views_.planner->setBeforeTakeOff(before_take_off);
  if (views_.candidates) views_.candidates->setBeforeTakeOff(before_take_off);
  emit chosenRouteChanged();
}

std::vector<int> MissionPresenter::chosenRoute() const {
  return outcome_ && outcome_->problem ? chosen_route_ : std::vector<int>{};
}

std::shared_ptr<const ReplanningProblem> MissionPresenter::chosenRouteProblem() const {
  return outcome_ && !chosen_route_.empty() ? outcome_->problem : nullptr;
}

PlanJob MissionPresenter::makeJob(const gui::PlanRequest& request) const {
  PlanJob job;
  job.scenario = doc_->scenario();
  job.planner = request.planner;
  job.params = request.params;
  job.curve_dt_s = curve_dt_s_;
  job.baseline = baseline_;  // the job takes its problem when it is of this very scenario
  job.risk = request.risk;
  job.risk_samples = request.risk_samples;
  job.prediction_samples = prediction_samples_;
  if (request.time_limit_s > 0.0)
    job.stop = job.stop | StopCondition::after(std::chrono::duration<double>(request.time_limit_s));
  if (request.max_calls > 0) job.stop = job.stop | StopCondition::maxCalls(request.max_calls);
  return job;
}

}  // namespace pdm::station
