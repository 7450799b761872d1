// SPDX-License-Identifier: GPL-3.0-or-later
// The Fly mode's timeline is written from the flight's typed events (core/loop/flight_event.h), no JSON
// read back: one known line per event type, the events in time order, counted up to a time T.
#include <QTest>

#include "flight_replay.h"
#include "station_test_support.h"

using namespace pdm;
using pdm::station::FlightReplay;
using pdm::station::timelineEvent;

class FlightReplayTest : public QObject {
  Q_OBJECT

 private slots:
  void eachEventTypeGivesItsTimelineLine() {
    ReplanEvent replan;
    replan.t_s = 250.0;
    replan.reason = ReplanReason::FaultDetected;
    replan.route = {4, 5, 1};
    replan.predicted_reward = 123.46;
    const std::vector<std::pair<FlightEvent, QString>> cases = {
        {FaultOnsetEvent{12.5, 2, 0.4, 1.0, 0.0},
         QStringLiteral("12.5 s  truth: motor 2 fault, efficiency 0.40")},
        {DetectionEvent{13.3, 2, 12.0, 0.9, 0.456, 7.5, false},
         QStringLiteral("13.3 s  DX: fault detected on motor 2, efficiency ≈ 0.46")},
        {DetectionEvent{14.0, 1, 12.0, 0.9, 0.5, 7.5, true},
         QStringLiteral("14.0 s  DX: fault detected on motor 1, efficiency ≈ 0.50 (false alarm)")},
        {DeviationEvent{300.0, "soc", 0.3126, 0.35, 0.6, 0.02},
         QStringLiteral("300 s  DM: soc left its band (0.313)")},
        {replan, QStringLiteral("250 s  DM: replan (fault_detected): 4 → 5 → 1, predicted reward 123.5")},
        {RouteCommandedEvent{15.4, {4, 5, 1}}, QStringLiteral("15.4 s  route commanded: 4 → 5 → 1")},
        {WaypointReachedEvent{100.125, 4}, QStringLiteral("100 s  waypoint 4 reached")},
        {LandedEvent{900.0, 1}, QStringLiteral("900 s  landed at home")},
        {FailureEvent{640.7, FailureReason::MotorTemperature},
         QStringLiteral("641 s  failure: motor too hot")},
    };
    for (const auto& [event, text] : cases) {
      const station::TimelineEvent e = timelineEvent(event);
      QCOMPARE(e.text, text);
      QCOMPARE(e.t_s, eventTime(event));
      QVERIFY(e.event == event);
    }
  }

  void theReplayOrdersTheFlightsEventsInTime() {
    auto flight = std::make_shared<FlightResult>();
    flight->duration_s = 50.0;
    flight->events = {WaypointReachedEvent{20.0, 3}, FaultOnsetEvent{10.0, 2, 0.4, 1.0, 0.0},
                      LandedEvent{40.0, 1}};
    const FlightReplay replay(flight, {1, 2, 3, 1});
    QCOMPARE(replay.events().size(), std::size_t{3});
    QVERIFY(std::holds_alternative<FaultOnsetEvent>(replay.events()[0].event));
    QVERIFY(std::holds_alternative<WaypointReachedEvent>(replay.events()[1].event));
    QCOMPARE(replay.events()[2].text, QStringLiteral("40.0 s  landed at home"));
    QCOMPARE(replay.eventCountBy(9.0), 0);
    QCOMPARE(replay.eventCountBy(20.0), 2);
    QCOMPARE(replay.eventCountBy(60.0), 3);
  }
};

PDM_WIDGET_TEST_MAIN(FlightReplayTest)
#include "flight_replay_test.moc"
