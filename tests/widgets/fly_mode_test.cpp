// SPDX-License-Identifier: GPL-3.0-or-later
// The station's Fly mode (issue 11, item 5) on paper-10wp-uncertain: the replay at mission time T shows the
// telemetry sample at T, the track flown up to it and the routes DM decided by T only, the events up to T;
// the flight runs off the GUI thread and the same seed replays the same flight; pause holds the time, step
// moves one telemetry sample, speed scales the clock; `pdm-station --fly --at T --screenshot` writes a PNG.
#include <QImage>
#include <QListWidget>
#include <QObject>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "fly_controller.h"
#include "fly_panel.h"
#include "fly_view.h"
#include "map_view.h"
#include "station_test_support.h"
#include "time_series_plot.h"

using pdm::station::FlyController;
using pdm::station::FlyView;
using pdm::station::MainWindow;

class FlyModeTest : public QObject {
  Q_OBJECT

  static constexpr std::uint64_t kSeed = 1;
  std::unique_ptr<MainWindow> window_;

  FlyView* view() const { return window_->flyView(); }
  FlyController* clock() const { return view()->controller(); }
  const pdm::FlightResult& flight() const { return clock()->replay()->flight(); }

 private slots:
  void initTestCase() {
    window_ = std::make_unique<MainWindow>(MainWindow::Options{.interactive = false});
    QVERIFY(window_->files()->openFile(pdm::test::scenarioPath("paper-10wp-uncertain.json")));
    window_->resize(1400, 900);
    window_->showTab(MainWindow::kFlyTab);
    QVERIFY(view()->flyNow(kSeed));
    QVERIFY(clock()->replay());
    QVERIFY2(!flight().replans.empty(), "the seeded fault should make DM replan");
    QVERIFY(!flight().bands.empty());
    QVERIFY(flight().telemetry.size() > 100);
  }

  void replayAtTShowsTheSampleAtTAndOnlyTheRoutesDecidedBeforeT() {
    const pdm::ReplanRecord first = flight().replans.front();
    const auto& telemetry = flight().telemetry;
    const std::vector<int> initial = window_->document()->scenario().initial_route;
    for (const double t : {first.t_s - 3.0, first.t_s + 3.0}) {
      clock()->seek(t);
      view()->refreshNow();
      const int i = clock()->replay()->sampleIndexAt(t);
      QVERIFY(i >= 0);
      const pdm::TelemetrySample& z = telemetry[static_cast<std::size_t>(i)];
      QVERIFY(z.t_s <= t + 1e-9);
      QVERIFY(static_cast<std::size_t>(i) + 1 == telemetry.size() ||
              telemetry[static_cast<std::size_t>(i) + 1].t_s > t);
      const pdm::gui::MapScene& scene = view()->mapView()->scene();
      QVERIFY(scene.vehicle.has_value());
      QCOMPARE(scene.vehicle->x(), z.x_m);
      QCOMPARE(scene.vehicle->y(), z.y_m);
      QCOMPARE(scene.flown_track.size(), i + 1);
      QCOMPARE(view()->voltagePlot()->seriesPointCount("voltage observed"), i + 1);
      QCOMPARE(view()->temperaturePlot()->seriesPointCount("motor 2 observed"), i + 1);
      int shown = 0;
      for (const auto& e : clock()->replay()->events()) shown += e.t_s <= t ? 1 : 0;
      QCOMPARE(view()->panel()->shownEvents(), shown);
      if (t < first.t_s) {
        QCOMPARE(scene.chosen_route, initial);
        QVERIFY(!scene.route_origin);
        QVERIFY(scene.candidate_routes.empty());
        QCOMPARE(view()->voltagePlot()->markerPositions().size(), 1);  // "now" only: no replan marker yet
      } else {
        QCOMPARE(scene.chosen_route, first.route);
        QVERIFY(scene.route_origin.has_value());
        QVERIFY(view()->voltagePlot()->markerPositions().contains(first.t_s));
      }
    }
  }

  void eachRoutesBandStartsAtItsDecision() {
    const auto& bands = flight().bands;
    QCOMPARE(bands.size(), flight().replans.size() + 1);  // take-off's, then one per replanning
    // The take-off band is the initial route's still to fly: without the home it starts from.
    const std::vector<int>& initial = window_->document()->scenario().initial_route;
    QCOMPARE(bands.front().route, std::vector<int>(initial.begin() + 1, initial.end()));
    for (std::size_t k = 0; k < bands.size(); ++k) {
      QVERIFY(bands[k].curves && !bands[k].curves->t_s.empty());
      QVERIFY(std::abs(bands[k].curves->t_s.front() - bands[k].t_s) <=
              clock()->replay()->sampleIntervalS() + 1e-9);
      if (k > 0) QCOMPARE(bands[k].route, flight().replans[k - 1].route);
    }
    QCOMPARE(clock()->replay()->bandIndexAt(0.0), 0);
    QCOMPARE(clock()->replay()->bandIndexAt(flight().replans.front().t_s), 1);
  }

  void sameSeedGivesTheSameReplayOffTheGuiThread() {
    const auto before = clock()->replay()->flight().events;
    const auto telemetry = clock()->replay()->flight().telemetry;
    QSignalSpy started(clock(), &FlyController::flightStarted);
    QSignalSpy ready(clock(), &FlyController::flightReady);
    QSignalSpy cancelled(clock(), &FlyController::flightCancelled);
    // Fly pressed twice: the first flight is cancelled and the newest request (kSeed) flies once it has
    // stopped; only that one is shown.
    view()->fly(kSeed + 1);
    view()->fly(kSeed);
    QCOMPARE(started.count(), 2);
    QVERIFY(clock()->running());  // the GUI thread is free while the flight is computed
    QVERIFY(ready.wait(240000));
    QCOMPARE(ready.count(), 1);
    QCOMPARE(cancelled.count(), 0);  // replaced, not cancelled by the operator
    QVERIFY(!clock()->running());
    QCOMPARE(clock()->seed(), kSeed);
    QVERIFY(flight().events == before);
    QCOMPARE(flight().telemetry.size(), telemetry.size());
    for (std::size_t k = 0; k < telemetry.size(); k += 50) {
      QCOMPARE(flight().telemetry[k].x_m, telemetry[k].x_m);
      QCOMPARE(flight().telemetry[k].voltage_v, telemetry[k].voltage_v);
    }
  }

  void cancelStopsTheFlightAndKeepsThePreviousReplay() {
    const auto before = flight().events;
    QSignalSpy cancelled(clock(), &FlyController::flightCancelled);
    QSignalSpy ready(clock(), &FlyController::flightReady);
    QVERIFY(!view()->panel()->cancelButton()->isEnabled());
    view()->fly(kSeed + 2);
    QVERIFY(clock()->running());
    QVERIFY(view()->panel()->cancelButton()->isEnabled());
    view()->panel()->cancelButton()->click();  // seconds before the flight could end
    QVERIFY(cancelled.wait(240000));
    QCOMPARE(ready.count(), 0);
    QVERIFY(!clock()->running());
    QVERIFY(!view()->panel()->cancelButton()->isEnabled());
    QCOMPARE(clock()->seed(), kSeed);  // the replay shown is still the previous flight
    QVERIFY(flight().events == before);
    QVERIFY(view()->panel()->playButton()->isEnabled());
  }

  void pauseHoldsTheTimeStepMovesOneSampleSpeedScalesTheClock() {
    clock()->seek(100.0);
    clock()->setSpeed(20.0);
    QSignalSpy playing(clock(), &FlyController::playingChanged);
    clock()->play();
    QVERIFY(clock()->playing());
    QCOMPARE(view()->panel()->playButton()->text(), QStringLiteral("Pause"));
    clock()->pause();
    QVERIFY(!clock()->playing());
    QCOMPARE(playing.count(), 2);
    const double held = clock()->time();
    QTest::qWait(3 * FlyController::kTickMs);
    QCOMPARE(clock()->time(), held);
    clock()->step();
    const double dt = clock()->replay()->sampleIntervalS();
    QVERIFY(clock()->time() > held);
    QVERIFY(clock()->time() <= held + dt + 1e-9);
    QCOMPARE(clock()->replay()->sampleIndexAt(clock()->time()), clock()->replay()->sampleIndexAt(held) + 1);
    const double t = clock()->time();
    clock()->tick();
    QCOMPARE(clock()->time(), t + 20.0 * FlyController::kTickMs / 1000.0);
    clock()->seek(1e9);
    QCOMPARE(clock()->time(), clock()->replay()->durationS());
  }

  void playingRunsToTheEndAndStops() {
    clock()->seek(clock()->replay()->durationS() - 2.0);
    clock()->setSpeed(100.0);
    clock()->play();
    QTRY_VERIFY_WITH_TIMEOUT(!clock()->playing(), 5000);
    QCOMPARE(clock()->time(), clock()->replay()->durationS());
    QCOMPARE(view()->panel()->shownEvents(), static_cast<int>(clock()->replay()->events().size()));
  }

  void commandLineFlyAtWritesThePng() {
    QTemporaryDir dir;
    const QString png = dir.filePath("fly.png");
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(PDM_STATION_BINARY), {pdm::test::scenarioPath("paper-10wp-uncertain.json"),
                                                 "--fly", "--seed", "1", "--at", "300", "--screenshot", png});
    QVERIFY(p.waitForFinished(240000));
    QCOMPARE(p.exitCode(), 0);
    const QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), QSize(1400, 900));
    pdm::test::keepScreenshot(image, "fly_at_300");

    p.start(QStringLiteral(PDM_STATION_BINARY), {pdm::test::scenarioPath("paper-10wp-uncertain.json"),
                                                 "--fly", "--at", "soon", "--screenshot", png});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 2);
    QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains("--at"));
  }

  void cleanupTestCase() { window_.reset(); }
};

PDM_WIDGET_TEST_MAIN(FlyModeTest)
#include "fly_mode_test.moc"
