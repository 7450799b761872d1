// SPDX-License-Identifier: GPL-3.0-or-later
// The Fly tab before its first flight and its time bar: the map shows the mission Fly would rehearse
// (waypoints, home, the initial route), following the document; the time slider spans the tab so that a
// 15-minute flight has a pixel per second or more at the window's 1400 pixels, a click on its groove goes to
// that time and an arrow key steps a second. No flight is computed here.
#include <QSignalSpy>
#include <QTest>
#include <cmath>

#include "fly_panel.h"
#include "fly_view.h"
#include "map_view.h"
#include "replay_slider.h"
#include "station_test_support.h"

using pdm::gui::FlyPanel;
using pdm::station::MainWindow;

class FlyTabTest : public QObject {
  Q_OBJECT

 private slots:
  void theMissionIsShownBeforeTheFirstFlight() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp.json")));
    w.resize(1400, 900);
    w.showTab(MainWindow::kFlyTab);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const pdm::Scenario& s = w.document()->scenario();
    const pdm::gui::MapScene& scene = w.flyView()->mapView()->scene();
    QCOMPARE(scene.waypoints, s.waypoints);
    QVERIFY(scene.home.has_value());
    QCOMPARE(scene.initial_route, s.initial_route);
    QCOMPARE(scene.chosen_route, std::vector<int>(s.initial_route.begin() + 1, s.initial_route.end()));
    QVERIFY(!scene.vehicle.has_value());  // nothing has flown
    // Every waypoint is inside the view.
    for (const pdm::Waypoint& wp : s.waypoints)
      QVERIFY(w.flyView()->mapView()->rect().contains(
          w.flyView()->mapView()->toScreen(wp.x_m, wp.y_m).toPoint()));
    pdm::test::keepScreenshot(w.grab().toImage(), "fly_tab_before_flight");
    // It follows the document until a flight is recorded.
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-07wp.json")));
    QCOMPARE(w.flyView()->mapView()->scene().waypoints.size(), std::size_t{7});
  }

  void theTimeSliderScrubsAFifteenMinuteFlightToTheSecond() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp.json")));
    w.resize(1400, 900);
    w.showTab(MainWindow::kFlyTab);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    FlyPanel* panel = w.flyView()->panel();
    panel->setFlight(900.0, {}, QStringLiteral("test"));
    pdm::gui::ReplaySlider* slider = panel->slider();
    QVERIFY2(slider->grooveSpanPx() >= 900,
             qPrintable(QString("%1 px for 900 s").arg(slider->grooveSpanPx())));

    QSignalSpy seek(panel, &FlyPanel::seekRequested);
    // A click on the groove, away from the handle (at 0 s), moves there at once.
    const int x = slider->width() * 3 / 4;
    QTest::mouseClick(slider, Qt::LeftButton, Qt::NoModifier, QPoint(x, slider->height() / 2));
    QCOMPARE(seek.count(), 1);
    const double t = seek[0][0].toDouble();
    QCOMPARE(t, slider->valueAt(x) / double(FlyPanel::kSliderStepsPerS));
    const double expected =
        900.0 * (x - slider->width() / 2.0 + slider->grooveSpanPx() / 2.0) / slider->grooveSpanPx();
    QVERIFY2(std::abs(t - expected) <= 1.5,
             qPrintable(QString("clicked at %1 s, expected about %2 s").arg(t).arg(expected)));
    // One pixel further is at most a second later.
    QVERIFY(slider->valueAt(x + 1) - slider->valueAt(x) <= FlyPanel::kSliderStepsPerS);
    // The arrow key steps one second.
    panel->setTime(t);
    seek.clear();
    slider->setFocus();
    QTest::keyClick(slider, Qt::Key_Right);
    QCOMPARE(seek.count(), 1);
    QCOMPARE(seek[0][0].toDouble(), t + 1.0);
  }

  void aClickOnTheGrooveOfAPanelAloneSeeksToo() {
    FlyPanel panel;
    panel.resize(360, 400);
    panel.setFlight(600.0, {}, QString());
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QSignalSpy seek(&panel, &FlyPanel::seekRequested);
    pdm::gui::ReplaySlider* slider = panel.slider();
    QTest::mouseClick(slider, Qt::LeftButton, Qt::NoModifier,
                      QPoint(slider->width() - 4, slider->height() / 2));
    QCOMPARE(seek.count(), 1);
    QVERIFY(seek[0][0].toDouble() > 580.0);  // near the end, not one page step from the start
  }
};

PDM_WIDGET_TEST_MAIN(FlyTabTest)
#include "fly_tab_test.moc"
