// SPDX-License-Identifier: GPL-3.0-or-later
// What a new user trips over in the station (issue 18): the Margin column is the `simulate --json` margin;
// a second fault goes through the Faults panel as its own fault with its own onset, and a refusal is shown
// beside it; opening a file says nothing about a changed mission, and a deterministic file leaves Risk-aware
// unticked; the title names the vehicle; an altitude out of reach is accepted with a warning; a restart
// reopens the last file (the bundled example only without one, untitled); Open Recent tells files of one
// name apart and keeps one entry per file.
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QStatusBar>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "candidate_list.h"
#include "default_scenario.h"
#include "edit_controller.h"
#include "fault_panel.h"
#include "mission/mission_flight.h"
#include "recent_files.h"
#include "startup_scenario.h"
#include "station_actions.h"
#include "station_test_support.h"
#include "waypoint_table_model.h"

using pdm::station::MainWindow;
using pdm::station::RecentFiles;

class StationFirstUseTest : public QObject {
  Q_OBJECT

  static int column(QTableWidget* t, const QString& header) {
    for (int c = 0; c < t->columnCount(); ++c)
      if (t->horizontalHeaderItem(c)->text() == header) return c;
    return -1;
  }
  static QString plannerStatus(MainWindow& w) {
    return w.plannerPanel()->findChild<QLabel*>("statusLabel")->text();
  }

 private slots:
  void theMarginColumnIsTheMarginSimulateReports() {
    MainWindow w(MainWindow::Options{.interactive = false});
    pdm::test::openAndPlan(w);
    const auto outcome = w.presenter()->outcome();
    QTableWidget* t = w.candidateList()->table();
    const int margin = column(t, "Margin");
    QVERIFY(margin >= 0);
    // `pdm simulate --route R --json`'s margin: end.min_margin of the flight from the replanning start.
    const pdm::Scenario& s = w.document()->scenario();
    for (int row = 1; row <= std::min(3, static_cast<int>(outcome->result.candidates.size())); ++row) {
      const std::vector<int>& route = w.candidateList()->candidateAt(row)->route;
      auto sim = outcome->problem->makeSimulator();
      const pdm::RouteOutcome flown = pdm::flyRoute(*sim, s, outcome->problem->start, route);
      QCOMPARE(t->item(row, margin)->text(), QString::number(flown.end.min_margin, 'f', 3));
    }
    // The initial route's: `simulate --initial`, from take-off.
    auto sim = outcome->problem->makeSimulator();
    const pdm::InitialFlight initial = pdm::flyInitialRoute(*sim, s, false);
    QCOMPARE(t->item(0, margin)->text(), QString::number(initial.outcome.end.min_margin, 'f', 3));
    QVERIFY(w.candidateList()->rankingNote(1).startsWith("#1: "));
    QVERIFY(!t->item(1, 0)->toolTip().isEmpty());
    w.resize(1400, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    pdm::test::keepScreenshot(w.grab().toImage(), "candidates_margin_column");
  }

  void aSecondFaultIsAddedEditedAndRemovedThroughTheFaultsPanel() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp.json")));
    auto* panel = w.findChild<pdm::gui::FaultPanel*>("faultPanel");
    QVERIFY(panel);
    panel->findChild<QComboBox*>("faultMotor")->setCurrentIndex(0);
    panel->findChild<QDoubleSpinBox*>("faultEfficiency")->setValue(0.6);
    panel->findChild<QRadioButton*>("faultAtTime")->setChecked(true);
    panel->findChild<QDoubleSpinBox*>("faultTime")->setValue(400.0);
    QVERIFY2(panel->addButton()->isEnabled(), qPrintable(panel->messageText()));
    panel->addButton()->click();  // the window is not shown: no layout, so no mouse
    QVERIFY2(w.document()->scenario().faults.size() == 2, qPrintable(panel->messageText()));
    QCOMPARE(panel->currentIndex(), 1);
    const pdm::MotorFault first = w.document()->scenario().faults[0];
    panel->findChild<QDoubleSpinBox*>("faultTime")->setValue(450.0);
    panel->applyButton()->click();
    QCOMPARE(w.document()->scenario().faults[1].onset.time_s, 450.0);
    QCOMPARE(w.document()->scenario().faults[0], first);  // its own onset: the first fault stays on its leg
    // Above the vehicle's nominal efficiency: not even offered.
    panel->findChild<QDoubleSpinBox*>("faultEfficiency")->setValue(0.9);
    QVERIFY(!panel->applyButton()->isEnabled() && !panel->addButton()->isEnabled());
    QVERIFY(panel->messageText().contains("edge540"));
    // A refusal of the loader's check is shown in the panel, beside the fault.
    pdm::MotorFault bad = first;
    bad.efficiency = 0.0;
    w.edits()->addFault(bad);
    QCOMPARE(w.document()->scenario().faults.size(), std::size_t{2});
    QVERIFY2(panel->messageText().startsWith("The fault was not added: /faults/2/efficiency"),
             qPrintable(panel->messageText()));
    // Remove the first: the second is left, with its own onset.
    panel->setCurrentIndex(0);
    panel->findChild<QPushButton*>("faultRemove")->click();
    QCOMPARE(w.document()->scenario().faults.size(), std::size_t{1});
    QCOMPARE(w.document()->scenario().faults[0].onset.time_s, 450.0);
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->scenario().faults[0], first);
  }

  void openingAFileSaysNothingAboutAChangedMission() {
    MainWindow w(MainWindow::Options{.interactive = false});
    pdm::test::openAndPlan(w);
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-07wp.json")));
    QVERIFY2(!plannerStatus(w).contains("changed"), qPrintable(plannerStatus(w)));
    // An edit after a plan does make it stale, and says so.
    w.plannerPanel()->setCurrentPlanner("exact");
    pdm::gui::PlanRequest request = w.plannerPanel()->request();
    request.time_limit_s = 0;
    QVERIFY(w.presenter()->planNow(request)->ok());
    w.edits()->moveWaypoint(3, 900.0, 900.0);
    QVERIFY2(plannerStatus(w).contains("The mission changed"), qPrintable(plannerStatus(w)));
  }

  void riskAwareIsUntickedOnADeterministicFile() {
    MainWindow w(MainWindow::Options{.interactive = false});
    auto* box = w.plannerPanel()->findChild<QCheckBox*>("riskAware");
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp-uncertain.json")));
    QVERIFY(box->isChecked() && box->isEnabled());
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp.json")));
    QVERIFY(!box->isChecked());
    QVERIFY(!box->isEnabled());
  }

  void theTitleNamesTheVehicle() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp.json")));
    QVERIFY2(w.windowTitle().contains("paper-10wp.json") && w.windowTitle().contains("edge540"),
             qPrintable(w.windowTitle()));
  }

  // A plain X11 session (no desktop theme) binds neither Save As nor Preferences: the station has its own.
  void saveAsAndSettingsHaveAShortcutEverywhere() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(!w.actions()->save_as->shortcut().isEmpty());
    QVERIFY(!w.actions()->settings->shortcut().isEmpty());
    QVERIFY(!w.actions()->quit->shortcut().isEmpty());
    QVERIFY(w.actions()->save_as->shortcut() != w.actions()->save->shortcut());
  }

  void anAltitudeOutOfReachIsAcceptedWithAWarning() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp.json")));
    auto* model = qobject_cast<pdm::gui::WaypointTableModel*>(w.waypointTable()->model());
    QVERIFY(model);
    const QModelIndex z = model->index(model->rowOf(5), static_cast<int>(pdm::gui::WaypointField::Z));
    QVERIFY(model->setData(z, 15000.0));
    QCOMPARE(w.document()->scenario().findWaypoint(5)->z_m, 15000.0);  // warned, not refused
    QVERIFY2(w.statusBar()->currentMessage().startsWith("Warning: Waypoint 5: the climb to 15000 m"),
             qPrintable(w.statusBar()->currentMessage()));
    QCOMPARE(model->data(z, Qt::BackgroundRole).value<QColor>(),
             pdm::gui::WaypointTableModel::kWarningBackground);
  }

  void aRestartReopensTheLastFileAndTheExampleOnlyWithoutOne() {
    RecentFiles recent;
    recent.clear();
    const pdm::station::StartupScenario none = pdm::station::startupScenario(&recent);
    QVERIFY(none.example);
    QCOMPARE(none.path, pdm::station::findBundledScenario());
    QTemporaryDir dir;
    const QString mine = dir.filePath("my-mission.json");
    QVERIFY(QFile::copy(pdm::test::scenarioPath("paper-08wp.json"), mine));
    recent.add(mine);
    recent.add(dir.filePath("deleted-since.json"));  // newest, but gone: skipped
    const pdm::station::StartupScenario last = pdm::station::startupScenario(&recent);
    QVERIFY(!last.example);
    QCOMPARE(last.path, QFileInfo(mine).canonicalFilePath());
    // The example opens untitled and unmodified: Save asks where, the example file is never overwritten,
    // and it does not join Open Recent.
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openExample(none.path));
    QVERIFY(w.document()->filePath().isEmpty());
    QVERIFY(!w.document()->isModified());
    QCOMPARE(w.document()->scenario().waypoints.size(), std::size_t{10});
    recent.clear();
  }

  // tools/run.sh names the bundled scenario on the command line: the station opens that as an example too,
  // while a copy of it elsewhere is the user's own file.
  void aBundledScenarioNamedOnTheCommandLineIsAnExample() {
    QVERIFY(pdm::station::isBundledScenario(pdm::test::scenarioPath("paper-10wp.json")));
    QVERIFY(pdm::station::isBundledScenario(pdm::test::scenarioPath("paper-07wp.json")));
    QTemporaryDir dir;
    const QString mine = dir.filePath("paper-10wp.json");
    QVERIFY(QFile::copy(pdm::test::scenarioPath("paper-10wp.json"), mine));
    QVERIFY(!pdm::station::isBundledScenario(mine));
    QVERIFY(!pdm::station::isBundledScenario(QString()));
  }

  void openRecentTellsFilesOfOneNameApartAndKeepsOneEntryPerFile() {
    RecentFiles recent;
    recent.clear();
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkpath("alpha/missions") && QDir(dir.path()).mkpath("beta/missions"));
    const QString a = dir.filePath("alpha/missions/survey.json"),
                  b = dir.filePath("beta/missions/survey.json");
    for (const QString& p : {a, b}) QVERIFY(QFile::copy(pdm::test::scenarioPath("paper-07wp.json"), p));
    recent.add(a);
    recent.add(b);
    recent.add(dir.filePath("alpha/missions/../missions/survey.json"));  // a again, spelt otherwise
    QCOMPARE(recent.files().size(), 2);
    QCOMPARE(recent.files().first(), QFileInfo(a).canonicalFilePath());
    const QStringList names = RecentFiles::menuNames(recent.files());
    QCOMPARE(names, (QStringList{QStringLiteral("survey.json — alpha/missions"),
                                 QStringLiteral("survey.json — beta/missions")}));
    QCOMPARE(RecentFiles::menuNames({"/x/one.json", "/y/two.json"}), (QStringList{"one.json", "two.json"}));
    QMenu menu;
    recent.attachMenu(&menu);
    QVERIFY(menu.actions().first()->text().contains("alpha"));
    // A list stored with duplicates (by an older version) is read back with one entry per file.
    QSettings().setValue("files/recent", QStringList{a, dir.filePath("alpha/./missions/survey.json"), b});
    QCOMPARE(RecentFiles().files().size(), 2);
    recent.clear();
  }
};

PDM_WIDGET_TEST_MAIN(StationFirstUseTest)
#include "station_first_use_test.moc"
