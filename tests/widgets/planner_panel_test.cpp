// SPDX-License-Identifier: GPL-3.0-or-later
// The planner panel's live figures: Elapsed is its own clock while a run lasts (a timer ticks it, reports or
// not), the result says the whole run and the search apart, and the Risk-aware box is ticked exactly for a
// stochastic mission, unticked (not only greyed) without uncertainty. The clock is the test's own: nothing
// here depends on the wall clock.
#include <QCheckBox>
#include <QLabel>
#include <QTest>

#include "planner_panel.h"
#include "planning/planner_registry.h"
#include "widget_test_support.h"

using pdm::gui::PlannerPanel;

class PlannerPanelTest : public QObject {
  Q_OBJECT

  static QString elapsed(PlannerPanel& p) { return p.findChild<QLabel*>("elapsedLabel")->text(); }
  static QCheckBox* riskBox(PlannerPanel& p) { return p.findChild<QCheckBox*>("riskAware"); }

 private slots:
  void elapsedTicksWhilePlanningWithoutProgressReports() {
    PlannerPanel panel;
    panel.setPlanners(pdm::makePlannerRegistry());
    qint64 now_ms = 0;
    panel.setClock([&] { return now_ms; });
    QVERIFY(!panel.isTicking());
    panel.setRunning(true);
    QVERIFY(panel.isTicking());  // the timer runs: Elapsed moves between the planner's reports
    now_ms = 3400;
    panel.tick();
    QCOMPARE(elapsed(panel), QStringLiteral("3.4 s"));
    // After the search the predictions report progress with no time of their own: Elapsed goes on.
    pdm::ProgressReport late;
    late.elapsed_s = 0.0;
    late.fraction = 0.5;
    now_ms = 4100;
    panel.showProgress(late);
    QCOMPARE(elapsed(panel), QStringLiteral("4.1 s"));
    now_ms = 9800;
    panel.setRunning(false);
    QVERIFY(!panel.isTicking());
    pdm::PlanResult r;
    r.planner = "beam";
    r.status = pdm::PlanStatus::Feasible;
    r.wall_s = 2.3;
    panel.showResult(r);
    QCOMPARE(elapsed(panel), QStringLiteral("9.8 s (search 2.3 s)"));
    // A plan on the calling thread (no run was timed) shows the search's own time.
    r.wall_s = 0.4;
    panel.showResult(r);
    QCOMPARE(elapsed(panel), QStringLiteral("400 ms"));
  }

  void riskAwareIsTickedOnlyForAStochasticMission() {
    PlannerPanel panel;
    panel.setPlanners(pdm::makePlannerRegistry());
    panel.setUncertainty(true, 0.05, 200, /*stochastic*/ true, /*reset*/ true);
    QVERIFY(riskBox(panel)->isChecked() && riskBox(panel)->isEnabled());
    QVERIFY(panel.riskAware());
    // A deterministic file opened next: unticked, not only greyed.
    panel.setUncertainty(false, 0.05, 200, false, true);
    QVERIFY(!riskBox(panel)->isChecked());
    QVERIFY(!riskBox(panel)->isEnabled());
    QCOMPARE(panel.request().risk, 0.0);
    // An uncertainty block in a deterministic mission: available, not ticked.
    panel.setUncertainty(true, 0.1, 50, false, true);
    QVERIFY(riskBox(panel)->isEnabled() && !riskBox(panel)->isChecked());
    // The operator's choice stays over edits of the same mission...
    riskBox(panel)->setChecked(true);
    panel.setUncertainty(true, 0.1, 50, false, false);
    QVERIFY(riskBox(panel)->isChecked());
    QCOMPARE(panel.request().risk, 0.1);
    // ...and another mission brings its own default.
    panel.setUncertainty(true, 0.1, 50, false, true);
    QVERIFY(!riskBox(panel)->isChecked());
  }
};

PDM_WIDGET_TEST_MAIN(PlannerPanelTest)
#include "planner_panel_test.moc"
