// SPDX-License-Identifier: GPL-3.0-or-later
// The station's predictions and plan job: a candidate's trajectory is the core's prediction after the
// flight up to the fault, exactly as one simulator flying on records it; a plan of the baseline's scenario
// takes the baseline's problem (take-off -> fault is flown once per document state) and, at the same curve
// interval, its initial prediction; every ranked candidate is predicted by the job, so the presenter never
// simulates on the GUI thread.
#include <QTest>

#include "mission/mission_flight.h"
#include "plan_job.h"
#include "planning/plan_service.h"
#include "route_prediction.h"
#include "station_test_support.h"

using namespace pdm::station;

namespace {

// The station's trajectory before it called the core: one simulator recording after pre_fault.
pdm::Trajectory flownOn(const pdm::ReplanningProblem& problem, const std::vector<int>& route, double dt_s) {
  pdm::Trajectory t = problem.pre_fault;
  auto sim = problem.makeSimulator(dt_s);
  (void)pdm::flyRoute(*sim, problem.scenario, problem.start, route, &t);
  return t;
}

bool sameTrajectory(const pdm::Trajectory& a, const pdm::Trajectory& b) {
  if (a.samples.size() != b.samples.size() || a.events.size() != b.events.size()) return false;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const auto &x = a.samples[i], &y = b.samples[i];
    if (x.t_s != y.t_s || x.x_m != y.x_m || x.y_m != y.y_m || x.z_m != y.z_m || x.soc != y.soc ||
        x.voltage_v != y.voltage_v || x.current_a != y.current_a || x.motor1_temp_c != y.motor1_temp_c ||
        x.motor2_temp_c != y.motor2_temp_c || x.energy_index != y.energy_index ||
        x.health_index != y.health_index || x.segment != y.segment)
      return false;
  }
  for (std::size_t i = 0; i < a.events.size(); ++i)
    if (a.events[i].type != b.events[i].type || a.events[i].t_s != b.events[i].t_s ||
        a.events[i].id != b.events[i].id || a.events[i].reason != b.events[i].reason)
      return false;
  return true;
}

// bt-safe ranks the full 20 candidates on paper-10wp, in a few tens of milliseconds.
constexpr const char* kPlanner = "bt-safe";

PlanJob jobFor(const pdm::Scenario& scenario, double curve_dt_s) {
  PlanJob job;
  job.scenario = scenario;
  job.planner = kPlanner;
  job.curve_dt_s = curve_dt_s;
  return job;
}

}  // namespace

class PlanJobTest : public QObject {
  Q_OBJECT

  pdm::Scenario scenario_ = pdm::test::loadBundled("paper-10wp.json");

 private slots:
  void candidateTrajectoryIsTheFlightBeforeTheFaultThenTheRoute() {
    const auto problem = pdm::buildReplanningProblem(scenario_);
    QVERIFY(problem->fault_occurred && !problem->pre_fault.samples.empty());
    for (double dt : {0.0, 2.0}) {
      const std::vector<int> route{4, 8, 7, 9, 1};
      const pdm::Trajectory t = predictTrajectory(*problem, route, dt);
      QVERIFY(t.samples.size() > problem->pre_fault.samples.size());
      QVERIFY(sameTrajectory(t, flownOn(*problem, route, dt)));
    }
    // Without a fault the route is flown from take-off: nothing to join.
    pdm::Scenario no_fault = scenario_;
    no_fault.faults.clear();
    const auto from_start = pdm::buildReplanningProblem(no_fault);
    QVERIFY(from_start->pre_fault.samples.empty());
    QVERIFY(sameTrajectory(predictTrajectory(*from_start, {2, 3, 1}), flownOn(*from_start, {2, 3, 1}, 0.0)));
  }

  void aCandidateKeepsThePlannersSummary() {
    const auto problem = pdm::buildReplanningProblem(scenario_);
    pdm::Candidate c;
    c.route = {4, 8, 7, 9, 1};
    c.reward = 123.0;
    const RoutePrediction p = predictCandidate(*problem, c, 5.0);
    QCOMPARE(p.summary.route, c.route);
    QCOMPARE(p.summary.reward, 123.0);
    QVERIFY(sameTrajectory(p.trajectory, flownOn(*problem, c.route, 5.0)));
  }

  void aPlanOfTheBaselinesScenarioTakesItsProblemAndInitialRoute() {
    auto baseline = std::make_shared<MissionBaseline>(predictBaseline(scenario_, 5.0));
    QVERIFY(baseline->problem);
    baseline->initial.summary.reward = -1.0;  // marks the baseline's own prediction
    PlanJob job = jobFor(scenario_, 5.0);
    job.baseline = baseline;
    const PlanOutcome same_dt = executePlanJob(job, nullptr);
    QVERIFY(same_dt.ok());
    QCOMPARE(same_dt.problem.get(), baseline->problem.get());
    QCOMPARE(same_dt.initial.summary.reward, -1.0);
    // Other curves: the problem is still shared, the initial route is predicted at the job's interval.
    job.curve_dt_s = 2.0;
    const PlanOutcome other_dt = executePlanJob(job, nullptr);
    QCOMPARE(other_dt.problem.get(), baseline->problem.get());
    QVERIFY(other_dt.initial.summary.reward != -1.0);
    QVERIFY(other_dt.initial.trajectory.samples.size() > baseline->initial.trajectory.samples.size());
  }

  void aBaselineOfAnotherScenarioIsNotUsed() {
    const auto baseline = std::make_shared<const MissionBaseline>(predictBaseline(scenario_, 5.0));
    pdm::Scenario edited = scenario_;
    edited.waypoints[4].x_m += 100.0;
    PlanJob job = jobFor(edited, 5.0);
    job.baseline = baseline;
    const PlanOutcome out = executePlanJob(job, nullptr);
    QVERIFY(out.ok());
    QVERIFY(out.problem.get() != baseline->problem.get());
    QCOMPARE(out.problem->scenario, edited);
  }

  void theJobPredictsEveryRankedCandidate() {
    const PlanOutcome out = executePlanJob(jobFor(scenario_, 5.0), nullptr);
    QVERIFY(out.ok());
    // More than the twelve the job used to predict, so the rows past them are covered too.
    QVERIFY2(out.result.candidates.size() > 12, qPrintable(QString::number(out.result.candidates.size())));
    QCOMPARE(out.candidates.size(), out.result.candidates.size());
    for (std::size_t i = 0; i < out.candidates.size(); ++i) {
      QCOMPARE(out.candidates[i].summary.route, out.result.candidates[i].route);
      QVERIFY(out.candidates[i].trajectory.samples.size() > out.problem->pre_fault.samples.size());
    }
  }

  // The job plans through the core's planning service: the same route and the same ranked rows as
  // `pdm plan` and the public API get for the same planner, row 1 the planner's answer (the one tie rule).
  void theJobRanksCandidatesAsThePlanningService() {
    for (const char* planner : {"bt", "bt-safe", "exact"}) {
      PlanJob job = jobFor(scenario_, 5.0);
      job.planner = planner;
      job.predicted_candidates = 0;
      job.prediction_samples = 0;
      const PlanOutcome out = executePlanJob(job, nullptr);
      QVERIFY(out.ok());
      pdm::PlanServiceRequest req;
      req.problem = pdm::buildReplanningProblem(scenario_);
      req.planner = planner;
      const pdm::PlanServiceResult run = pdm::runPlan(req);
      QCOMPARE(out.result.best_route, run.result.best_route);
      QCOMPARE(out.result.candidates.size(), run.result.candidates.size());
      for (std::size_t i = 0; i < run.result.candidates.size(); ++i)
        QCOMPARE(out.result.candidates[i].route, run.result.candidates[i].route);
      QVERIFY(!out.result.candidates.empty());
      QCOMPARE(out.result.candidates.front().route, out.result.best_route);
    }
  }

  void thePresenterPlansOnTheBaselinesProblemAndHasEveryRow() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp.json")));
    MissionPresenter* presenter = w.presenter();
    presenter->refreshBaselineNow();
    w.plannerPanel()->setCurrentPlanner(kPlanner);
    QVERIFY(presenter->planNow(w.plannerPanel()->request())->ok());
    QVERIFY(presenter->baseline() && presenter->baseline()->problem);
    QCOMPARE(presenter->outcome()->problem.get(), presenter->baseline()->problem.get());
    const int rows = static_cast<int>(presenter->outcome()->result.candidates.size());
    QVERIFY(rows > 12);
    for (int row = 0; row <= rows; ++row) QVERIFY(presenter->predictionFor(row) != nullptr);
    QVERIFY(presenter->predictionFor(rows + 1) == nullptr);
  }
};

PDM_WIDGET_TEST_MAIN(PlanJobTest)
#include "plan_job_test.moc"
