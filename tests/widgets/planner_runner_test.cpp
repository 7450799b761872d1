// SPDX-License-Identifier: GPL-3.0-or-later
// The planner runner: a job runs on its own thread, progress and the result arrive as queued signals on
// the GUI thread, cancel stops a long search promptly with status Stopped, and the event loop keeps turning.
#include <QElapsedTimer>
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

  void cancelStopsALongSearchPromptly() {
    PlannerRunner runner;
    QSignalSpy progress(&runner, &PlannerRunner::progress);
    QSignalSpy finished(&runner, &PlannerRunner::finished);
    QVERIFY(runner.start(longJob()));
    QVERIFY(progress.wait(20000));  // it is searching
    QElapsedTimer since_cancel;
    since_cancel.start();
    runner.cancel();
    QVERIFY(finished.wait(20000));
    // Uncancelled this search runs for many seconds; cancelled it returns within a few node evaluations.
    QVERIFY2(since_cancel.elapsed() < 5000, qPrintable(QString::number(since_cancel.elapsed())));
    const auto result = finished[0][0].value<pdm::PlanResult>();
    QCOMPARE(result.status, pdm::PlanStatus::Stopped);
    QVERIFY(result.has_solution);  // anytime: the best route so far
  }

  void eventLoopKeepsTurningAndCancelButtonIsHandled() {
    PlannerRunner runner;
    pdm::gui::PlannerPanel panel;
    panel.setPlanners(pdm::makePlannerRegistry());
    connect(&runner, &PlannerRunner::started, &panel, [&] { panel.setRunning(true); });
    connect(&runner, &PlannerRunner::progress, &panel, &pdm::gui::PlannerPanel::showProgress);
    connect(&panel, &pdm::gui::PlannerPanel::cancelRequested, &runner, &PlannerRunner::cancel);
    connect(&runner, &PlannerRunner::finished, &panel, [&] { panel.setRunning(false); });
    int ticks = 0;
    QTimer ticker;
    ticker.setInterval(10);
    connect(&ticker, &QTimer::timeout, this, [&] { ++ticks; });
    ticker.start();
    QSignalSpy finished(&runner, &PlannerRunner::finished);
    QVERIFY(runner.start(longJob()));
    auto* cancel = panel.findChild<QPushButton*>("cancelButton");
    QVERIFY(cancel && cancel->isEnabled());
    int ticks_at_click = -1;
    QTimer::singleShot(400, this, [&] {
      ticks_at_click = ticks;
      QTest::mouseClick(cancel, Qt::LeftButton);
    });
    QVERIFY(finished.wait(30000));
    QVERIFY2(ticks_at_click >= 10, qPrintable(QString("timer fired %1 times in 400 ms").arg(ticks_at_click)));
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
