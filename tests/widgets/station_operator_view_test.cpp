// SPDX-License-Identifier: GPL-3.0-or-later
// The operator's view in the assembled station, offscreen: after a plan the chosen route's track and the
// selected ones are on the map, the candidate list has each row's point of no return, the leg table shows
// the chosen route's legs; View > Predicted Tracks hides the tracks and is kept in the settings; QGC's own
// MissionPlanner.waypoints, imported, is shown whole with its tracks far outside its 200 m.
#include <QDockWidget>
#include <QMenuBar>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "candidate_list.h"
#include "leg_table.h"
#include "main_window.h"
#include "map_view.h"
#include "mission_presenter.h"
#include "route_palette.h"
#include "station_actions.h"
#include "station_settings.h"
#include "station_test_support.h"

using namespace pdm::station;

class StationOperatorViewTest : public QObject {
  Q_OBJECT

  void show(MainWindow& w) {
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCoreApplication::processEvents();
  }

 private slots:
  void aPlanShowsTracksPointsOfNoReturnAndTheChosenLegs() {
    MainWindow w(MainWindow::Options{.interactive = false});
    pdm::test::openAndPlan(w);
    const auto outcome = w.presenter()->outcome();
    const pdm::gui::MapScene& scene = w.mapView()->scene();
    QCOMPARE(scene.tracks.size(), std::size_t{1});
    QVERIFY(scene.tracks.front().chosen);
    QCOMPARE(scene.tracks.front().color, pdm::gui::routeColor(1));
    // The track is the prediction of the curves, from the fault on.
    const auto* chosen = w.presenter()->predictionFor(1);
    QVERIFY(chosen);
    QCOMPARE(scene.tracks.front().points.back(),
             QPointF(chosen->trajectory.samples.back().x_m, chosen->trajectory.samples.back().y_m));

    // Every row has its point of no return: the initial route's at its failure, the best route needs none.
    QTableWidget* candidates = w.candidateList()->table();
    int column = -1;  // found by its header: the P(failure) columns follow it
    for (int c = 0; c < candidates->columnCount(); ++c)
      if (candidates->horizontalHeaderItem(c)->text() == "No return (s)") column = c;
    QVERIFY(column >= 0);
    for (int row = 0; row < candidates->rowCount(); ++row) QVERIFY(candidates->item(row, column));
    const pdm::Candidate* initial = w.candidateList()->candidateAt(0);
    QCOMPARE(candidates->item(0, column)->text(), QString::number(initial->failure_time_s, 'f', 0));
    QCOMPARE(candidates->item(1, column)->text(), QString("always"));

    // The leg table is the chosen route's.
    pdm::gui::LegTable* legs = w.legTable();
    QCOMPARE(legs->rowCount(), static_cast<int>(outcome->result.best_route.size()));
    QVERIFY(legs->summary().startsWith("#1"));

    // Adding the initial route to the selection adds its track, with its point of no return.
    w.candidateList()->selectRows({0, 1});
    QCOMPARE(w.mapView()->scene().tracks.size(), std::size_t{2});
    bool marked = false;
    for (const auto& t : w.mapView()->scene().tracks)
      marked = marked || (!t.chosen && t.no_return.has_value());
    QVERIFY(marked);
    QVERIFY2(legs->summary().startsWith("#1"), "the legs stay the chosen route's");
    w.candidateList()->selectRows({0});
    QVERIFY(legs->summary().startsWith("initial"));
    QVERIFY(legs->summary().contains("fails: not enough thrust"));
    show(w);
    pdm::test::keepScreenshot(w.grab().toImage(), "station_operator_view");
  }

  void theTrackToggleIsAViewActionKeptInTheSettings() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QAction* toggle = w.actions()->show_tracks;
    QVERIFY(toggle->isCheckable());
    QVERIFY(toggle->isChecked());
    QVERIFY(w.mapView()->tracksVisible());
    toggle->trigger();
    QVERIFY(!w.mapView()->tracksVisible());
    QVERIFY(!w.settings().show_tracks);
    StationSettings s = w.settings();
    w.applySettings(StationSettings{});
    QVERIFY(toggle->isChecked());
    QVERIFY(w.mapView()->tracksVisible());
    QTemporaryDir dir;
    {
      QSettings store(dir.filePath("s.ini"), QSettings::IniFormat);
      s.save(store);
    }
    QSettings store(dir.filePath("s.ini"), QSettings::IniFormat);
    QCOMPARE(StationSettings::load(store).show_tracks, false);
    bool in_view_menu = false;
    for (QAction* menu : w.menuBar()->actions())
      if (menu->menu() && menu->text().remove('&') == "View")
        in_view_menu = menu->menu()->actions().contains(toggle);
    QVERIFY(in_view_menu);
  }

  void theImportedQgcTestMissionIsShownWithItsTracks() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->importMissionFile(
        QStringLiteral(PDM_SOURCE_DIR "/tests/data/qgc/MissionPlanner.waypoints")));
    w.presenter()->refreshBaselineNow();
    show(w);
    w.plannerPanel()->setCurrentPlanner("beam");
    pdm::gui::PlanRequest request = w.plannerPanel()->request();
    request.time_limit_s = 0;
    QVERIFY(w.presenter()->planNow(request)->result.has_solution);
    QCoreApplication::processEvents();
    const pdm::gui::MapView* map = w.mapView();
    QVERIFY(!map->scene().tracks.empty());
    // The map refitted to the tracks, which reach far beyond the waypoints (all within 200 m of home).
    double farthest = 0.0;
    for (const QPointF& p : map->scene().tracks.front().points) {
      farthest = std::max(farthest, std::hypot(p.x(), p.y()));
      QVERIFY(map->rect().contains(map->toScreen(p.x(), p.y()).toPoint()));
    }
    QVERIFY2(farthest > 400.0, qPrintable(QString::number(farthest)));
    pdm::test::keepScreenshot(w.grab().toImage(), "station_missionplanner");
  }
};

PDM_WIDGET_TEST_MAIN(StationOperatorViewTest)
#include "station_operator_view_test.moc"
