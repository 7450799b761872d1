// SPDX-License-Identifier: GPL-3.0-or-later
// The assembled station, offscreen: the main views render what they must (the chosen route in its colour
// on the map, the 70 C line on the temperature plot), a bad file is refused and the document stays, files
// round-trip, autosave writes a loadable recovery file, settings persist.
#include <QComboBox>
#include <QLabel>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "about_dialog.h"
#include "autosave_manager.h"
#include "candidate_list.h"
#include "curve_panel.h"
#include "edit_controller.h"
#include "file_controller.h"
#include "leg_table.h"
#include "main_window.h"
#include "map_view.h"
#include "mission_presenter.h"
#include "plan_request.h"
#include "waypoint_field.h"
#include "planner_panel.h"
#include "recent_files.h"
#include "settings_dialog.h"
#include "station_actions.h"
#include "station_settings.h"
#include "station_test_support.h"
#include "time_series_plot.h"

using namespace pdm::station;

class StationTest : public QObject {
  Q_OBJECT

  // The shared open-and-plan, then the window shown at a fixed size for the screenshots.
  void openPlanAndShow(MainWindow& w) {
    pdm::test::openAndPlan(w);
    if (QTest::currentTestFailed()) return;
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
  }

 private slots:
  void mapViewShowsTheChosenRouteInItsColour() {
    MainWindow w(MainWindow::Options{.interactive = false});
    openPlanAndShow(w);
    w.showTab(MainWindow::kMapTab);
    // The straight legs are drawn thick in the route's colour when the predicted tracks are off (with them
    // on, the legs are faint guides under the track: operator_view_test checks the track).
    w.actions()->show_tracks->setChecked(false);
    QCoreApplication::processEvents();
    const QImage image = w.grab().toImage();
    pdm::test::keepScreenshot(image, "station_map");
    const pdm::gui::MapView* map = w.mapView();
    const auto& scene = map->scene();
    QVERIFY(scene.fault_point.has_value());
    QCOMPARE(scene.chosen_route, w.presenter()->outcome()->result.best_route);
    const QVector<QPointF> route = scene.routeAfterFault(scene.chosen_route);
    int hits = 0, tries = 0;
    for (int leg = 1; leg < route.size(); ++leg)
      for (double f : {0.3, 0.6}) {
        const QPointF p = map->toScreen(route[leg - 1].x() + (route[leg].x() - route[leg - 1].x()) * f,
                                        route[leg - 1].y() + (route[leg].y() - route[leg - 1].y()) * f);
        ++tries;
        hits += pdm::test::hasColourNear(image, map->mapTo(&w, p.toPoint()), scene.chosen_color) ? 1 : 0;
      }
    QVERIFY2(hits >= tries - 1,
             qPrintable(QString("%1 of %2 route points in the route's colour").arg(hits).arg(tries)));
    // Every waypoint is on screen as a filled marker.
    for (const pdm::Waypoint& wp : scene.waypoints)
      QVERIFY(map->rect().contains(map->toScreen(wp.x_m, wp.y_m).toPoint()));
  }

  void curvesViewShowsTheMotorLimitLine() {
    MainWindow w(MainWindow::Options{.interactive = false});
    openPlanAndShow(w);
    w.showTab(MainWindow::kCurvesTab);
    QCoreApplication::processEvents();
    pdm::gui::TimeSeriesPlot* temps = w.curvePanel()->plot(pdm::gui::CurvePanel::kTemperaturePlot);
    temps->replotNow();
    QVERIFY(temps->seriesCount() >= 3);
    const QImage image = w.grab().toImage();
    pdm::test::keepScreenshot(image, "station_curves");
    const QPoint left = temps->mapTo(&w, temps->toPixel(50, 70).toPoint());
    const QPoint right = temps->mapTo(&w, temps->toPixel(700, 70).toPoint());
    const double coverage = pdm::test::rowCoverage(image, left.y(), left.x(), right.x(), QColor(214, 39, 40));
    QVERIFY2(coverage > 0.3, qPrintable(QString("70 C line covers %1 of its row").arg(coverage)));
  }

  // With no fault the station plans the whole mission before take-off: the panel and the candidate list say
  // so, the candidates and their curves start at take-off, and no flight before a fault is drawn.
  void withoutAFaultItPlansBeforeTakeOff() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("preflight-15wp-s2.json")));
    w.presenter()->refreshBaselineNow();
    w.plannerPanel()->setCurrentPlanner("alns");
    pdm::gui::PlanRequest request = w.plannerPanel()->request();
    request.time_limit_s = 0;
    const auto outcome = w.presenter()->planNow(request);
    QVERIFY(outcome->ok() && outcome->result.has_solution);
    const auto* context = w.plannerPanel()->findChild<QLabel*>("contextLabel");
    QVERIFY(context);
    QVERIFY2(context->text().contains("before take-off"), qPrintable(context->text()));
    QCOMPARE(w.candidateList()->table()->horizontalHeaderItem(0)->text(), QString("Route from take-off"));
    QVERIFY(!w.mapView()->scene().fault_point.has_value());
    QVERIFY(w.mapView()->scene().flown_track.isEmpty());
    // The chosen route's predicted curves run from take-off, at home, to landing.
    const pdm::Candidate* best = w.candidateList()->candidateAt(1);
    QVERIFY(best && best->feasible);
    QCOMPARE(best->reward, outcome->result.best_reward);
    QVERIFY(best->route.size() > 10);  // a survey: most of the 14 waypoints
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    pdm::test::keepScreenshot(w.grab().toImage(), "station_before_take_off");
    // A mission with a fault is replanned after it, and says so.
    pdm::test::openAndPlan(w);
    QVERIFY2(context->text().contains("after the fault"), qPrintable(context->text()));
    QCOMPARE(w.candidateList()->table()->horizontalHeaderItem(0)->text(), QString("Route after the fault"));
  }

  void badFileIsRefusedAndTheDocumentStays() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-07wp.json")));
    const pdm::Scenario before = w.document()->scenario();
    QTemporaryDir dir;
    const QString bad = dir.filePath("bad.json");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"fileType": "pdm-scenario", "version": 1, "name": "x", "vehicle": "edge540",
               "waypoints": [{"id": 1, "x_m": 0, "y_m": 0, "z_m": 0, "bank_deg": 80}],
               "initial_route": [1, 7, 1]})");
    f.close();
    QSignalSpy failed(w.files(), &FileController::loadFailed);
    QVERIFY(!w.files()->openFile(bad));
    QCOMPARE(failed.count(), 1);
    const QStringList problems = failed[0][1].toStringList();
    QVERIFY(problems.size() >= 2);
    QVERIFY(problems.join("\n").contains("/waypoints/0/bank_deg"));
    QCOMPARE(w.document()->scenario(), before);
    QVERIFY(w.document()->filePath().endsWith("paper-07wp.json"));
  }

  // An orienteering instance (pdm import) has a point, not an aircraft: it opens, says it cannot be flown
  // here, and it can be planned: the candidates are the planner's routes, with nothing flown.
  void aKinematicScenarioOpensSaysItCannotBeFlownAndIsPlanned() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QTemporaryDir dir;
    const QString path = dir.filePath("op.json");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"fileType": "pdm-scenario", "version": 1, "name": "op", "vehicle": "kinematic",
               "waypoints": [{"id": 1, "x_m": 0, "y_m": 0, "z_m": 0, "reward": 0},
                             {"id": 2, "x_m": 3, "y_m": 0, "z_m": 0, "reward": 5},
                             {"id": 3, "x_m": 0, "y_m": 4, "z_m": 0, "reward": 7}],
               "initial_route": [1, 1],
               "planning": {"distance": "euclidean", "budget": 10}})");
    f.close();
    QVERIFY(w.files()->openFile(path));
    // No aircraft: no altitude, airspeed or bank to edit, no faults to inject.
    QVERIFY(w.waypointTable()->isColumnHidden(static_cast<int>(pdm::gui::WaypointField::Airspeed)));
    QVERIFY(!w.waypointTable()->isColumnHidden(static_cast<int>(pdm::gui::WaypointField::Reward)));
    QVERIFY(!w.findChild<QWidget*>("faultPanel")->isEnabled());
    QVERIFY2(w.windowTitle().contains("kinematic point"), qPrintable(w.windowTitle()));
    QSignalSpy status(w.presenter(), &MissionPresenter::statusMessage);
    w.presenter()->refreshBaselineNow();
    QStringList said;
    for (const QList<QVariant>& m : status) said << m[0].toString();
    QVERIFY2(said.join("\n").contains("kinematic scenario"), qPrintable(said.join("\n")));
    const QTableWidgetItem* initial = w.candidateList()->table()->item(0, 0);
    QVERIFY(initial);
    QCOMPARE(initial->text(), QString("initial route: cannot be flown"));
    pdm::gui::PlanRequest request = w.plannerPanel()->request();
    request.time_limit_s = 0;
    const auto outcome = w.presenter()->planNow(request);
    QVERIFY(outcome);
    QVERIFY2(outcome->ok(), outcome->error.c_str());
    // Budget 10: 1 -> 3 -> 1 (8 long, reward 7) is the best; 1 -> 2 -> 3 -> 1 is 12 long.
    QVERIFY(outcome->result.has_solution);
    QCOMPARE(outcome->result.best_route, (std::vector<int>{3, 1}));
    QCOMPARE(outcome->result.best_reward, 7.0);
    QVERIFY(!outcome->candidates.empty());
    QVERIFY(outcome->candidates.front().trajectory.samples.empty());
    QCOMPARE(w.candidateList()->table()->item(0, 0)->text(), QString("initial route: cannot be flown"));
    QVERIFY(w.candidateList()->table()->item(1, 0)->text().contains("3"));
    QCOMPARE(w.presenter()->chosenRoute(), (std::vector<int>{3, 1}));
    QVERIFY2(w.legTable()->summary().contains("not flown"), qPrintable(w.legTable()->summary()));
    // An aircraft's mission again: every column and panel is back.
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-08wp.json")));
    QVERIFY(!w.waypointTable()->isColumnHidden(static_cast<int>(pdm::gui::WaypointField::Airspeed)));
    QVERIFY(w.findChild<QWidget*>("faultPanel")->isEnabled());
  }

  void saveWritesAFileThatOpensToTheSameMission() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-08wp.json")));
    w.edits()->addWaypoint(-800, 2500);
    QVERIFY(w.document()->isModified());
    QVERIFY(w.isWindowModified());
    QTemporaryDir dir;
    const QString path = dir.filePath("saved.json");
    QVERIFY(w.files()->saveTo(path));
    QVERIFY(!w.document()->isModified());
    const pdm::Scenario saved = w.document()->scenario();
    QVERIFY(w.files()->openFile(path));
    QCOMPARE(w.document()->scenario(), saved);
    QCOMPARE(w.document()->filePath(), QFileInfo(path).absoluteFilePath());
  }

  void autosaveWritesALoadableRecoveryFile() {
    Document doc;
    doc.reset(pdm::test::loadBundled("paper-09wp.json"), "/somewhere/paper-09wp.json");
    QString written;
    {
      AutosaveManager autosave(&doc);
      QVERIFY(!autosave.saveNow());  // nothing to recover yet
      pdm::Waypoint w = doc.scenario().waypoints[2];
      w.reward = 99;
      doc.setWaypoint(w);
      doc.reset(doc.scenario(), doc.filePath(), true);
      QVERIFY(autosave.saveNow());
      written = autosave.filePath();
      const auto loaded = pdm::loadScenarioFile(written.toStdString());
      QVERIFY(loaded.ok());
      QCOMPARE(loaded.scenario->waypoints[2].reward, 99.0);
      // A running station's own file is not offered for recovery.
      for (const auto& r : AutosaveManager::recoverable()) QVERIFY(r.autosave_path != written);
    }
    QVERIFY(!QFile::exists(written));  // a clean exit leaves nothing behind
  }

  void settingsArePersisted() {
    StationSettings s;
    s.default_planner = "bt";
    s.curve_dt_s = 2.5;
    s.units = {pdm::gui::UnitSystem::Aviation};
    s.autosave_interval_s = 30;
    QTemporaryDir dir;
    {
      QSettings store(dir.filePath("s.ini"), QSettings::IniFormat);
      s.save(store);
    }
    QSettings store(dir.filePath("s.ini"), QSettings::IniFormat);
    QCOMPARE(StationSettings::load(store), s);
  }

  void theHeuristicIsTheDefaultPlanner() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QCOMPARE(w.plannerPanel()->currentPlanner(), QStringLiteral("beam"));
  }

  void runButtonPlansInTheBackgroundAndShowsTheResult() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp.json")));
    w.plannerPanel()->setCurrentPlanner("bt-safe");
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy done(w.presenter(), &MissionPresenter::planFinished);
    auto* run = w.plannerPanel()->findChild<QPushButton*>("runButton");
    QVERIFY(run && run->isEnabled());
    QTest::mouseClick(run, Qt::LeftButton);
    QVERIFY(w.presenter()->runner()->isRunning());
    QVERIFY(done.wait(60000));
    const auto outcome = w.presenter()->outcome();
    QVERIFY(outcome && outcome->result.has_solution);
    QCOMPARE(w.candidateList()->rowCount(), static_cast<int>(outcome->result.candidates.size()) + 1);
    QCOMPARE(w.candidateList()->selectedRows(), (QList<int>{1}));
    QCOMPARE(w.mapView()->scene().chosen_route, outcome->result.best_route);
    QVERIFY(w.curvePanel()->plot(pdm::gui::CurvePanel::kTemperaturePlot)->seriesCount() == 3);
    // Comparing two candidates overlays both.
    w.candidateList()->selectRows({0, 1});
    QCOMPARE(w.curvePanel()->plot(pdm::gui::CurvePanel::kTemperaturePlot)->seriesCount(), 6);
    w.showTab(MainWindow::kCurvesTab);
    QCoreApplication::processEvents();
    pdm::test::keepScreenshot(w.grab().toImage(), "station_curves_overlay");
  }

  void tableEditGoesThroughTheUndoStack() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp.json")));
    QAbstractItemModel* model = w.waypointTable()->model();
    const QModelIndex reward = model->index(3, static_cast<int>(pdm::gui::WaypointField::Reward));
    QVERIFY(model->setData(reward, 90));
    QCOMPARE(w.document()->scenario().waypoints[3].reward, 90.0);
    QCOMPARE(model->data(reward, Qt::EditRole).toDouble(), 90.0);
    QVERIFY(!model->setData(reward, -5));
    QCOMPARE(w.document()->scenario().waypoints[3].reward, 90.0);
    w.document()->undoStack()->undo();
    QCOMPARE(model->data(reward, Qt::EditRole).toDouble(), 71.0);
    QVERIFY(!w.document()->isModified());
  }

  void aboutNamesTheLibraryVersions() {
    const QString text = AboutDialog::versionsText();
    QVERIFY(text.contains(QStringLiteral("Qt %1").arg(qVersion())));
    QVERIFY(text.contains("QCustomPlot 2.1"));
    QVERIFY(text.contains("SUNDIALS 6."));
    QVERIFY(text.contains("Eigen 3."));
  }

  void settingsDialogReturnsTheEditedValues() {
    StationSettings initial;
    SettingsDialog dialog(initial, {"beam", "bt", "exact"});
    QCOMPARE(dialog.settings(), initial);
    dialog.findChild<QComboBox*>("defaultPlanner")->setCurrentIndex(3);
    dialog.findChild<QDoubleSpinBox*>("curveDt")->setValue(1.5);
    dialog.findChild<QComboBox*>("displayUnits")->setCurrentIndex(1);
    const StationSettings edited = dialog.settings();
    QCOMPARE(edited.default_planner, QStringLiteral("exact"));
    QCOMPARE(edited.curve_dt_s, 1.5);
    QCOMPARE(edited.units.system, pdm::gui::UnitSystem::Aviation);
  }

  void recentFilesAreNewestFirstWithoutDuplicates() {
    RecentFiles recent;
    recent.clear();
    for (int i = 0; i < RecentFiles::kMax + 3; ++i) recent.add(QStringLiteral("/tmp/m%1.json").arg(i));
    recent.add("/tmp/m5.json");
    QCOMPARE(recent.files().size(), RecentFiles::kMax);
    QCOMPARE(recent.files().first(), QStringLiteral("/tmp/m5.json"));
    QCOMPARE(recent.files().count("/tmp/m5.json"), 1);
    QCOMPARE(RecentFiles().files(), recent.files());  // persisted
    recent.clear();
  }

  void aCrashedSessionsFileIsOfferedForRecovery() {
    QDir().mkpath(AutosaveManager::directory());
    const QString left = QDir(AutosaveManager::directory()).filePath("autosave-crashed.json");
    pdm::saveScenarioFile(pdm::test::loadBundled("paper-07wp.json"), left.toStdString());
    QFile source(left + ".source");
    QVERIFY(source.open(QIODevice::WriteOnly));
    source.write("/missions/paper-07wp.json");
    source.close();
    const auto found = AutosaveManager::recoverable();
    auto it =
        std::find_if(found.begin(), found.end(), [&](const auto& r) { return r.autosave_path == left; });
    QVERIFY(it != found.end());
    QCOMPARE(it->original_path, QStringLiteral("/missions/paper-07wp.json"));
    AutosaveManager::removeRecovery(*it);
    QVERIFY(!QFile::exists(left));
  }

  void editingTheMissionMakesThePlanStale() {
    MainWindow w(MainWindow::Options{.interactive = false});
    openPlanAndShow(w);
    QVERIFY(w.presenter()->outcome());
    QVERIFY(!w.mapView()->scene().chosen_route.empty());
    auto* best = w.plannerPanel()->findChild<QLabel*>("bestLabel");
    QVERIFY(best && best->text().contains("377"));
    w.edits()->moveWaypoint(9, 1300, 6000);
    QVERIFY(!w.presenter()->outcome());
    QVERIFY(w.mapView()->scene().chosen_route.empty());
    QCOMPARE(best->text(), QStringLiteral("-"));   // no stale figures beside the changed mission
    w.document()->undoStack()->undo();
    QCOMPARE(w.mapView()->scene().find(9)->x_m, 1200.0);
  }
};

PDM_WIDGET_TEST_MAIN(StationTest)
#include "station_test.moc"
