// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A recorded flight (flyMission's FlightResult) read back at a mission time T, for the Fly mode: the
// telemetry sample at T, the routes DM had decided by T (the initial route before any), the band stored for
// the active route, the event timeline up to T from the flight's typed events (loop/flight_event.h). A pure
// function of the recording and T, so play, pause, step and seek are cheap and two replays of one seed
// agree. Immutable after construction; safe to share between threads as a const snapshot.
#include <QString>
#include <memory>
#include <vector>

#include "loop/flight_result.h"

namespace pdm::station {

struct TimelineEvent {
  FlightEvent event;  // the flight's
  double t_s = 0.0;
  QString text;  // one line for the timeline
};

class FlightReplay {
 public:
  FlightReplay(std::shared_ptr<const FlightResult> flight, std::vector<int> initial_route);

  [[nodiscard]] const FlightResult& flight() const { return *flight_; }
  [[nodiscard]] double durationS() const;
  // The telemetry interval (1 / sensors.rate_hz as recorded), 1 s without telemetry.
  [[nodiscard]] double sampleIntervalS() const;
  // Index of the last telemetry sample at or before T; -1 before the first.
  [[nodiscard]] int sampleIndexAt(double t_s) const;
  // The time of the next telemetry sample after T (T itself past the last).
  [[nodiscard]] double nextSampleTime(double t_s) const;
  // The replannings decided at or before T, in time order.
  [[nodiscard]] std::vector<ReplanRecord> replansBy(double t_s) const;
  // The route DM wants flown at T: the last decided by T, else the initial route.
  [[nodiscard]] std::vector<int> activeRoute(double t_s) const;
  // Index in flight().bands of the band stored last at or before T (the take-off band at T = 0); -1
  // without bands.
  [[nodiscard]] int bandIndexAt(double t_s) const;
  [[nodiscard]] const std::vector<TimelineEvent>& events() const { return events_; }
  [[nodiscard]] int eventCountBy(double t_s) const;  // events with t_s <= T

 private:
  std::shared_ptr<const FlightResult> flight_;
  std::vector<int> initial_route_;
  std::vector<TimelineEvent> events_;
};

// The timeline's line for one event of the flight: "12.5 s  waypoint 3 reached".
[[nodiscard]] TimelineEvent timelineEvent(const FlightEvent& event);

}  // namespace pdm::station
