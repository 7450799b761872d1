// SPDX-License-Identifier: GPL-3.0-or-later
// The map: gestures become intents (move, add, remove), the view itself never changes the scene, zoom keeps
// the point under the cursor, and the chosen route is drawn in its colour.
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include "io/geodesy.h"
#include "map_view.h"
#include "widget_test_support.h"

using pdm::gui::MapView;

class MapViewTest : public QObject {
  Q_OBJECT

  pdm::Scenario scenario_ = pdm::test::loadBundled("paper-10wp.json");

  pdm::gui::MapScene scene() const {
    pdm::gui::MapScene s;
    s.waypoints = scenario_.waypoints;
    s.initial_route = scenario_.initial_route;
    s.fault_point = QPointF(2000, 3400);
    s.flown_track = {QPointF(0, 0), QPointF(500, 2500), QPointF(2000, 3400)};
    s.candidate_routes = {{4, 8, 7, 9, 1}, {7, 9, 8, 1}};
    s.chosen_route = {4, 8, 7, 9, 1};
    s.chosen_color = QColor(0, 158, 115);
    return s;
  }

  void show(MapView& view) {
    view.resize(900, 700);
    view.setScene(scene());
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
  }

  QPointF at(const MapView& view, int id) const {
    const pdm::Waypoint* w = view.scene().find(id);
    return view.toScreen(w->x_m, w->y_m);
  }

 private slots:
  void draggingAWaypointEmitsTheMoveIntent() {
    MapView view;
    show(view);
    QSignalSpy moved(&view, &MapView::waypointMoved);
    const QPointF from = at(view, 4), to = from + QPointF(60, -40);
    const QPointF world = view.transform().toWorld(to);
    pdm::test::drag(&view, from, to);
    QCOMPARE(moved.count(), 1);
    QCOMPARE(moved[0][0].toInt(), 4);
    QVERIFY(std::abs(moved[0][1].toDouble() - world.x()) < 1e-6);
    QVERIFY(std::abs(moved[0][2].toDouble() - world.y()) < 1e-6);
    // The view asks; the owner decides: the waypoint is still where the scene says.
    QCOMPARE(view.scene().find(4)->x_m, 3800.0);
  }

  void draggingHomePansInsteadOfMoving() {
    MapView view;
    show(view);
    QSignalSpy moved(&view, &MapView::waypointMoved);
    const QPointF home = at(view, 1);
    pdm::test::drag(&view, home, home + QPointF(80, 30));
    QCOMPARE(moved.count(), 0);
    QVERIFY(std::abs(at(view, 1).x() - (home.x() + 80)) < 1.0);  // the map moved under the cursor
  }

  void doubleClickOnTheGroundRequestsANewWaypoint() {
    MapView view;
    show(view);
    QSignalSpy add(&view, &MapView::waypointAddRequested);
    QSignalSpy activated(&view, &MapView::waypointActivated);
    const QPointF empty = view.toScreen(-1500, 5000);
    pdm::test::sendMouse(&view, QEvent::MouseButtonDblClick, empty, Qt::LeftButton, Qt::LeftButton);
    QCOMPARE(add.count(), 1);
    QVERIFY(std::abs(add[0][0].toDouble() + 1500) < 1.0 && std::abs(add[0][1].toDouble() - 5000) < 1.0);
    pdm::test::sendMouse(&view, QEvent::MouseButtonDblClick, at(view, 9), Qt::LeftButton, Qt::LeftButton);
    QCOMPARE(add.count(), 1);
    QCOMPARE(activated.count(), 1);
    QCOMPARE(activated[0][0].toInt(), 9);
  }

  void deleteRemovesTheSelectedWaypointButNeverHome() {
    MapView view;
    show(view);
    QSignalSpy remove(&view, &MapView::waypointRemoveRequested);
    QSignalSpy selected(&view, &MapView::waypointSelected);
    pdm::test::sendMouse(&view, QEvent::MouseButtonPress, at(view, 7), Qt::LeftButton, Qt::LeftButton);
    pdm::test::sendMouse(&view, QEvent::MouseButtonRelease, at(view, 7), Qt::LeftButton, Qt::NoButton);
    QCOMPARE(selected.count(), 1);
    QCOMPARE(view.selectedWaypoint(), 7);
    QTest::keyClick(&view, Qt::Key_Delete);
    QCOMPARE(remove.count(), 1);
    QCOMPARE(remove[0][0].toInt(), 7);
    view.setSelectedWaypoint(1);
    QTest::keyClick(&view, Qt::Key_Delete);
    QCOMPARE(remove.count(), 1);
  }

  void wheelZoomKeepsThePointUnderTheCursor() {
    MapView view;
    show(view);
    const QPointF cursor(300, 250);
    const QPointF world = view.transform().toWorld(cursor);
    const double scale = view.transform().scale();
    QWheelEvent wheel(cursor, view.mapToGlobal(cursor), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    QVERIFY(view.transform().scale() > scale * 1.3);
    const QPointF after = view.transform().toScreen(world);
    QVERIFY(std::abs(after.x() - cursor.x()) < 0.5 && std::abs(after.y() - cursor.y()) < 0.5);
  }

  void fitToMissionShowsEveryWaypoint() {
    MapView view;
    show(view);
    view.zoomIn();
    view.zoomIn();
    view.zoomIn();
    view.fitToMission();
    for (const pdm::Waypoint& w : scenario_.waypoints)
      QVERIFY(view.rect().contains(at(view, w.id).toPoint()));
  }

  void cursorIsReportedInWgs84ThroughTheCoreGeodesy() {
    MapView view;
    pdm::gui::MapScene s = scene();
    s.home = scenario_.home;
    view.resize(900, 700);
    view.setScene(s);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QSignalSpy local(&view, &MapView::cursorMoved);
    QSignalSpy geo(&view, &MapView::cursorGeodeticMoved);
    pdm::test::sendMouse(&view, QEvent::MouseMove, view.toScreen(1200.0, -800.0), Qt::NoButton, Qt::NoButton);
    QCOMPARE(local.count(), 1);
    QCOMPARE(geo.count(), 1);
    QVERIFY(std::abs(local[0][0].toDouble() - 1200.0) < 1e-6);
    QVERIFY(std::abs(local[0][1].toDouble() + 800.0) < 1e-6);
    const pdm::GeodeticPoint expected = pdm::LocalFrame(scenario_.home).toGeodetic(1200.0, -800.0, 0.0);
    const double lat = geo[0][0].toDouble(), lon = geo[0][1].toDouble();
    QVERIFY2(std::abs(lat - expected.lat_deg) < 1e-9 && std::abs(lon - expected.lon_deg) < 1e-9,
             qPrintable(QString("%1, %2 instead of %3, %4")
                            .arg(lat, 0, 'f', 9)
                            .arg(lon, 0, 'f', 9)
                            .arg(expected.lat_deg, 0, 'f', 9)
                            .arg(expected.lon_deg, 0, 'f', 9)));
    // 800 m south and 1200 m east of home, not home itself.
    QVERIFY(lat < scenario_.home.lat_deg - 0.005 && lon > scenario_.home.lon_deg + 0.01);
  }

  void withoutAHomeTheCursorHasNoGeodeticPosition() {
    MapView view;
    show(view);  // scene() sets no home
    QSignalSpy local(&view, &MapView::cursorMoved);
    QSignalSpy geo(&view, &MapView::cursorGeodeticMoved);
    pdm::test::sendMouse(&view, QEvent::MouseMove, QPointF(100, 100), Qt::NoButton, Qt::NoButton);
    QCOMPARE(local.count(), 1);
    QCOMPARE(geo.count(), 0);
    QVERIFY(!view.geodeticAt(QPointF(100, 100)));
  }

  void chosenRouteIsDrawnInItsColour() {
    MapView view;
    show(view);
    const QImage image = view.grab().toImage();
    pdm::test::keepScreenshot(image, "map_view");
    const QColor chosen = view.scene().chosen_color;
    // Along the first leg after the fault (fault point -> 4) and along 8 -> 7.
    const QPointF fault = view.toScreen(2000, 3400), wp4 = at(view, 4), wp8 = at(view, 8), wp7 = at(view, 7);
    int hits = 0;
    for (double f : {0.25, 0.35, 0.65, 0.75}) {
      hits += pdm::test::hasColourNear(image, fault + (wp4 - fault) * f, chosen) ? 1 : 0;
      hits += pdm::test::hasColourNear(image, wp8 + (wp7 - wp8) * f, chosen) ? 1 : 0;
    }
    QVERIFY2(hits >= 7,
             qPrintable(QString("only %1 of 8 points on the chosen route have its colour").arg(hits)));
    // The fault marker and a waypoint are drawn where they belong.
    QVERIFY(pdm::test::hasColourNear(image, fault, pdm::gui::MapPainter::kFault, 3));
    QVERIFY(pdm::test::hasColourNear(image, at(view, 9), pdm::gui::MapPainter::kWaypoint, 5));
    // Far from every route: background.
    QVERIFY(!pdm::test::hasColourNear(image, view.toScreen(-2200, 5800), chosen, 3));
  }

  // A point of no return near the right edge: its label turns to the diamond's west and stays on the map.
  void theNoReturnLabelStaysOnTheMap() {
    MapView view;
    show(view);
    pdm::gui::MapScene s = scene();
    pdm::gui::MapTrack track;
    track.points = {QPointF(3800, 6000), QPointF(3800, 1440)};  // from the north: clear of the label
    track.color = QColor(200, 0, 200);
    track.chosen = true;
    track.no_return = QPointF(3800, 1440);
    track.no_return_t_s = 412;
    s.tracks = {track};
    view.setScene(s);
    view.setViewport(QPointF(3800 - 420 / 0.2, 1440), 0.2);  // the diamond 30 px from the right edge
    const QPointF c = view.toScreen(3800, 1440);
    QVERIFY(std::abs(c.x() - (view.width() - 30)) < 2.0);
    const QImage image = view.grab().toImage();
    pdm::test::keepScreenshot(image, "map_view_no_return_edge");
    const QColor text = track.color.darker(140);
    bool west = false;
    for (double dx = 20; dx <= 90 && !west; dx += 10)
      west = pdm::test::hasColourNear(image, c + QPointF(-dx, 12), text, 6);
    QVERIFY2(west, "no label text west of the diamond");
  }
};

PDM_WIDGET_TEST_MAIN(MapViewTest)
#include "map_view_test.moc"
