// SPDX-License-Identifier: GPL-3.0-or-later
// The planner runner: a job runs on its own thread, progress and the result arrive as queued signals on
// the GUI thread, cancel stops a long search with status Stopped, and the event loop keeps turning.
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <QTimer>

#include "planner_panel.h"
#include "planner_runner.h"
#include "planning/planner_registry.h"
#include "widget_test_support.h"

using namespace pdm::station;

class PlannerRunnerTest : public QObject {
  Q_OBJECT

  // Without a fault the whole mission is replanned from take-off: backtracking needs many seconds.
  PlanJob longJob() const {
    PlanJob job;
    job.scenario = pdm::test::loadBundled("paper-10wp.json");
    job.scenario.faults.clear();
    job.planner = "bt-safe";
    return job;
  }

 private slots:
  void runReportsProgressAndDeliversTheResult() {
    PlannerRunner runner;
    PlanJob job;
    job.scenario = pdm::test::loadBundled("paper-10wp.json");
    job.planner = "bt-safe";
    QSignalSpy started(&runner, &PlannerRunner::started);
    QSignalSpy progress(&runner, &PlannerRunner::progress);
    QSignalSpy finished(&runner, &PlannerRunner::finished);
    QThread* gui_thread = QThread::currentThread();
    bool progress_on_gui_thread = true;
    connect(&runner, &PlannerRunner::progress, this, [&] {
      progress_on_gui_thread = progress_on_gui_thread && QThread::currentThread() == gui_thread;
    });
    QVERIFY(runner.start(job));
    QCOMPARE(started.count(), 1);
    QVERIFY(runner.isRunning());
    QVERIFY(finished.wait(60000));
    QVERIFY(!runner.isRunning());
    QVERIFY(progress.count() >= 1);
    QVERIFY(progress_on_gui_thread);
    const auto last = progress.last()[0].value<pdm::ProgressReport>();
    const auto result = finished[0][0].value<pdm::PlanResult>();
    QCOMPARE(result.status, pdm::PlanStatus::Optimal);
    QVERIFY(result.has_solution);
    QCOMPARE(result.best_route.back(), 1);
    QCOMPARE(last.calls, result.counters.calls);
    // The outcome carries the trajectories the curves need.
    const PlanOutcomePtr outcome = runner.lastOutcome();
    QVERIFY(outcome && outcome->problem);
    QVERIFY(!outcome->candidates.empty());
    QVERIFY(outcome->candidates[0].trajectory.samples.size() > outcome->problem->pre_fault.samples.size());
    QCOMPARE(outcome->candidates[0].summary.route, result.candidates[0].route);
    QVERIFY(!outcome->initial.trajectory.samples.empty());
  }

  // Uncancelled this search would end Optimal after many seconds; cancelled it ends Stopped with the best
  // route so far. No wall-clock figure: the verdict does not depend on the machine's speed.
  void cancelStopsALongSearch() {
    PlannerRunner runner;
    QSignalSpy progress(&runner, &PlannerRunner::progress);
    QSignalSpy finished(&runner, &PlannerRunner::finished);
    QVERIFY(runner.start(longJob()));
    QVERIFY(progress.wait(20000));  // it is searching
    runner.cancel();
    QVERIFY(finished.wait(20000));
    const auto result = finished[0][0].value<pdm::PlanResult>();
    QCOMPARE(result.status, pdm::PlanStatus::Stopped);
    QVERIFY(result.has_solution);  // anytime: the best route so far
  }

  // The GUI thread's timer keeps firing while the search runs; on its tenth tick the Cancel button is
  // clicked, and that click stops the search (Stopped, not Optimal).
  void eventLoopKeepsTurningAndCancelButtonIsHandled() {
    PlannerRunner runner;
    pdm::gui::PlannerPanel panel;
    panel.setPlanners(pdm::makePlannerRegistry());
    connect(&runner, &PlannerRunner::started, &panel, [&] { panel.setRunning(true); });
    connect(&runner, &PlannerRunner::progress, &panel, &pdm::gui::PlannerPanel::showProgress);
    connect(&panel, &pdm::gui::PlannerPanel::cancelRequested, &runner, &PlannerRunner::cancel);
    connect(&runner, &PlannerRunner::finished, &panel, [&] { panel.setRunning(false); });
    QSignalSpy finished(&runner, &PlannerRunner::finished);
    QVERIFY(runner.start(longJob()));
    auto* cancel = panel.findChild<QPushButton*>("cancelButton");
    QVERIFY(cancel && cancel->isEnabled());
    int ticks = 0;
    bool running_at_click = false;
    QTimer ticker;
    ticker.setInterval(10);
    connect(&ticker, &QTimer::timeout, this, [&] {
      if (++ticks != 10) return;
      running_at_click = runner.isRunning();
      QTest::mouseClick(cancel, Qt::LeftButton);
    });
    ticker.start();
    QVERIFY(finished.wait(30000));
    QVERIFY(ticks >= 10);
    QVERIFY(running_at_click);
    QCOMPARE(finished[0][0].value<pdm::PlanResult>().status, pdm::PlanStatus::Stopped);
    QVERIFY(!cancel->isEnabled());
    QVERIFY(panel.findChild<QPushButton*>("runButton")->isEnabled());
  }

  void oneJobAtATime() {
    PlannerRunner runner;
    QSignalSpy finished(&runner, &PlannerRunner::finished);
    QVERIFY(runner.start(longJob()));
    QVERIFY(!runner.start(longJob()));
    runner.cancel();
    QVERIFY(finished.wait(20000));
    QCOMPARE(finished.count(), 1);
  }

  void badParameterIsReportedNotRun() {
    PlannerRunner runner;
    QSignalSpy failed(&runner, &PlannerRunner::failed);
    QSignalSpy finished(&runner, &PlannerRunner::finished);
    PlanJob job = longJob();
    job.params["no_such_parameter"] = "1";
    QVERIFY(runner.start(job));
    QVERIFY(failed.wait(10000));
    QVERIFY(failed[0][0].toString().contains("no_such_parameter"));
    QCOMPARE(finished.count(), 0);
    QVERIFY(!runner.isRunning());
  }
};

PDM_WIDGET_TEST_MAIN(PlannerRunnerTest)
#include "planner_runner_test.moc"
