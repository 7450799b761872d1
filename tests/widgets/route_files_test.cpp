// SPDX-License-Identifier: GPL-3.0-or-later
// Route files from the station (docs/formats.md#route-files-in-the-station-file-menu), offscreen: File > Export route writes the chosen
// candidate route in the format of the file's extension and core's importer reads it back; without a chosen
// route nothing is written and the action is disabled; File > Import mission makes the document's scenario
// from a .plan / .waypoints file, and a broken file is refused with its problems while the document stays.
// Exported missions end as the settings say (return-to-launch or land, ArduPilot or PX4).
// The status bar shows the cursor in WGS84 as well as in local metres.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "file_controller.h"
#include "io/geodesy.h"
#include "io/route_export.h"
#include "io/route_import.h"
#include "main_window.h"
#include "map_view.h"
#include "mission_presenter.h"
#include "plan_request.h"
#include "planner_panel.h"
#include "route_export_controller.h"
#include "settings_dialog.h"
#include "station_actions.h"
#include "station_settings.h"
#include "station_test_support.h"

using namespace pdm::station;

class RouteFilesTest : public QObject {
  Q_OBJECT

  static void writeText(const QString& path, const QByteArray& text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
  }

 private slots:
  void exportWritesTheChosenRouteSoThatCoreReadsItBack() {
    MainWindow w(MainWindow::Options{.interactive = false});
    pdm::test::openAndPlan(w);
    const std::vector<int> route = w.presenter()->chosenRoute();
    QVERIFY(!route.empty());
    QCOMPARE(route.back(), 1);  // ends at home
    QVERIFY(w.routeExport()->canExport());
    QVERIFY(w.actions()->export_route->isEnabled());
    const pdm::Scenario& s = w.document()->scenario();
    QTemporaryDir dir;
    for (const char* name : {"chosen.plan", "chosen.waypoints"}) {
      const QString path = dir.filePath(name);
      const RouteExportController::Outcome outcome = w.routeExport()->exportRoute(path);
      QVERIFY2(outcome.written, qPrintable(outcome.error));
      const pdm::RouteImportResult back = pdm::importRouteFile(path.toStdString());
      QVERIFY2(back.ok(), name);
      QCOMPARE(*back.home, s.home);
      // One waypoint item per id of the route, final home excluded, in order, within a millimetre.
      QCOMPARE(back.waypoints.size(), route.size() - 1);
      for (std::size_t i = 0; i + 1 < route.size(); ++i) {
        const pdm::Waypoint* want = s.findWaypoint(route[i]);
        QVERIFY(want);
        QVERIFY2(std::abs(back.waypoints[i].position.x_m - want->x_m) < 1e-3 &&
                     std::abs(back.waypoints[i].position.y_m - want->y_m) < 1e-3 &&
                     std::abs(back.waypoints[i].position.z_m - want->z_m) < 1e-3,
                 qPrintable(QString("%1: waypoint %2 moved").arg(name).arg(route[i])));
      }
    }
  }

  void exportedCsvCarriesThePredictions() {
    MainWindow w(MainWindow::Options{.interactive = false});
    pdm::test::openAndPlan(w);
    QTemporaryDir dir;
    const QString path = dir.filePath("chosen.CSV");  // the extension decides, whatever its case
    QVERIFY(w.routeExport()->exportRoute(path).written);
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.first(), QString::fromUtf8(pdm::kRouteCsvHeader.data(), pdm::kRouteCsvHeader.size()));
    QCOMPARE(lines.size(), static_cast<qsizetype>(w.presenter()->chosenRoute().size()) + 1);
    // A feasible chosen route: every row has an arrival time, SoC and motor temperature.
    for (int i = 1; i < lines.size(); ++i) QVERIFY2(!lines[i].endsWith(','), qPrintable(lines[i]));
  }

  // Settings > "Exported missions end with" / "Autopilot": the .plan names PX4 and ends with a land item at
  // home, the .waypoints ends with NAV_LAND; the defaults end with return-to-launch for ArduPilot.
  void exportFollowsTheMissionEndSettings() {
    MainWindow w(MainWindow::Options{.interactive = false});
    pdm::test::openAndPlan(w);
    QTemporaryDir dir;
    auto lastPlanItem = [&](const QString& path) {
      QFile f(path);
      if (!f.open(QIODevice::ReadOnly)) return QJsonObject{};
      const QJsonObject mission = QJsonDocument::fromJson(f.readAll()).object()["mission"].toObject();
      return QJsonObject{{"firmwareType", mission["firmwareType"]},
                         {"command", mission["items"].toArray().last().toObject()["command"]}};
    };
    auto lastWaypointsCommand = [&](const QString& path) {
      QFile f(path);
      if (!f.open(QIODevice::ReadOnly)) return -1;
      const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
      return lines.last().split('\t').value(3).toInt();
    };
    constexpr int kRtl = 20, kLand = 21, kArduPilot = 3, kPx4 = 12;
    QVERIFY(w.routeExport()->exportRoute(dir.filePath("default.plan")).written);
    QVERIFY(w.routeExport()->exportRoute(dir.filePath("default.waypoints")).written);
    QCOMPARE(lastPlanItem(dir.filePath("default.plan"))["command"].toInt(), kRtl);
    QCOMPARE(lastPlanItem(dir.filePath("default.plan"))["firmwareType"].toInt(), kArduPilot);
    QCOMPARE(lastWaypointsCommand(dir.filePath("default.waypoints")), kRtl);

    StationSettings edited;
    edited.export_land = true;
    edited.export_firmware = pdm::Firmware::Px4;
    SettingsDialog dialog(edited, {"beam"});
    QCOMPARE(dialog.settings(), edited);  // the dialog shows and returns them
    w.routeExport()->setMissionEnd(true, pdm::Firmware::Px4);
    QVERIFY(w.routeExport()->exportRoute(dir.filePath("land.plan")).written);
    QVERIFY(w.routeExport()->exportRoute(dir.filePath("land.waypoints")).written);
    QCOMPARE(lastPlanItem(dir.filePath("land.plan"))["command"].toInt(), kLand);
    QCOMPARE(lastPlanItem(dir.filePath("land.plan"))["firmwareType"].toInt(), kPx4);
    QCOMPARE(lastWaypointsCommand(dir.filePath("land.waypoints")), kLand);

    // Persisted, and a hand-edited unknown autopilot falls back to ArduPilot.
    QSettings store(dir.filePath("s.ini"), QSettings::IniFormat);
    edited.save(store);
    QCOMPARE(StationSettings::load(store), edited);
    store.setValue("export/firmware", "betaflight");
    QCOMPARE(StationSettings::load(store).export_firmware, pdm::Firmware::ArduPilot);
  }

  void withoutAChosenRouteNothingIsExported() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp.json")));
    w.presenter()->refreshBaselineNow();
    QVERIFY(!w.routeExport()->canExport());
    QVERIFY(!w.actions()->export_route->isEnabled());
    QTemporaryDir dir;
    const RouteExportController::Outcome outcome = w.routeExport()->exportRoute(dir.filePath("r.plan"));
    QVERIFY(!outcome.written);
    QVERIFY(outcome.error.contains("no chosen route"));
    QVERIFY(!QFile::exists(dir.filePath("r.plan")));
  }

  void anExtensionThatNamesNoFormatIsRefused() {
    MainWindow w(MainWindow::Options{.interactive = false});
    pdm::test::openAndPlan(w);
    QTemporaryDir dir;
    const RouteExportController::Outcome outcome = w.routeExport()->exportRoute(dir.filePath("r.txt"));
    QVERIFY(!outcome.written);
    QVERIFY2(outcome.error.contains(".plan"), qPrintable(outcome.error));
    QVERIFY(!QFile::exists(dir.filePath("r.txt")));
  }

  void importMakesTheScenarioFromAMissionFile() {
    MainWindow w(MainWindow::Options{.interactive = false});
    pdm::test::openAndPlan(w);
    const pdm::Scenario original = w.document()->scenario();
    const std::vector<int> route = w.presenter()->chosenRoute();
    QTemporaryDir dir;
    const QString path = dir.filePath("mission.waypoints");
    QVERIFY(w.routeExport()->exportRoute(path).written);
    QSignalSpy loaded(w.files(), &FileController::loaded);
    QVERIFY(w.files()->importMissionFile(path));
    QCOMPARE(loaded.count(), 1);
    const pdm::Scenario& s = w.document()->scenario();
    // As `pdm import`: home is waypoint 1 and the anchor, the file's waypoints 2..n+1, route 1..n+1,1.
    QCOMPARE(s.home, original.home);
    QCOMPARE(s.waypoints.size(), route.size());
    QCOMPARE(s.initial_route.front(), 1);
    QCOMPARE(s.initial_route.back(), 1);
    QCOMPARE(s.initial_route.size(), route.size() + 1);
    QVERIFY(s.faults.empty());
    QCOMPARE(s.name, std::string("Imported from mission.waypoints"));
    const pdm::Waypoint* first = original.findWaypoint(route.front());
    QVERIFY(std::abs(s.waypoints[1].x_m - first->x_m) < 1e-3 &&
            std::abs(s.waypoints[1].y_m - first->y_m) < 1e-3);
    // Not a scenario file: no file name, and modified so that closing asks to save.
    QVERIFY(w.document()->filePath().isEmpty());
    QVERIFY(w.document()->isModified());
  }

  void aBrokenMissionFileIsRefusedAndTheDocumentStays() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-07wp.json")));
    const pdm::Scenario before = w.document()->scenario();
    QTemporaryDir dir;
    const QString bad = dir.filePath("broken.waypoints");
    writeText(
        bad,
        "QGC WPL "
        "110\n0\t1\t0\t16\t0\t0\t0\t0\t37.1\t-76.3\t3\t1\n1\t0\t3\t16\t0\t0\t0\t0\tnorth\t-76.3\t100\t1\n");
    QSignalSpy failed(w.files(), &FileController::loadFailed);
    QVERIFY(!w.files()->importMissionFile(bad));
    QCOMPARE(failed.count(), 1);
    const QString problems = failed[0][1].toStringList().join("\n");
    QVERIFY2(problems.contains("line 3"), qPrintable(problems));
    QCOMPARE(w.document()->scenario(), before);
    QVERIFY(w.document()->filePath().endsWith("paper-07wp.json"));
    QVERIFY(!w.document()->isModified());
  }

  void statusBarShowsTheCursorInWgs84AndLocalMetres() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp.json")));
    w.presenter()->refreshBaselineNow();
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    pdm::gui::MapView* map = w.mapView();
    pdm::test::sendMouse(map, QEvent::MouseMove, map->toScreen(1000.0, 2000.0), Qt::NoButton, Qt::NoButton);
    const auto* label = w.findChild<QLabel*>("cursorPosition");
    QVERIFY(label);
    const pdm::GeodeticPoint expected =
        pdm::LocalFrame(w.document()->scenario().home).toGeodetic(1000.0, 2000.0, 0.0);
    const QString text = label->text();
    QVERIFY2(text.contains(QString::number(expected.lat_deg, 'f', 6)), qPrintable(text));
    QVERIFY2(text.contains(QString::number(expected.lon_deg, 'f', 6)), qPrintable(text));
    QVERIFY2(text.contains("x ") && text.contains("y "), qPrintable(text));
  }
};

PDM_WIDGET_TEST_MAIN(RouteFilesTest)
#include "route_files_test.moc"
