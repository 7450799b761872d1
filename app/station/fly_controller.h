// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Fly mode's flight job and replay clock: flies the mission once (flyMission, a pure function of the
// scenario and the seed) on a thread of its own (flight_job.h), then replays the recording on a QTimer at
// the chosen speed (mission seconds per wall second). Play, pause, step (one telemetry sample) and seek
// only move the replay time, so they are cheap and deterministic. GUI thread only; the worker gets copies.
#include <QObject>
#include <QTimer>
#include <memory>
#include <optional>
#include <thread>
#include <utility>

#include "flight_job.h"
#include "flight_replay.h"
#include "mission/scenario.h"

namespace pdm::station {

class FlyController : public QObject {
  Q_OBJECT

 public:
  static constexpr int kTickMs = 50;

  explicit FlyController(QObject* parent = nullptr);
  ~FlyController() override;

  // Flies on the flight thread; flightReady() or flightFailed() follows. A flight still running is
  // cancelled and the newest request flies once it has stopped.
  void start(const Scenario& scenario, std::uint64_t seed);
  // Flies on this thread (the screenshot, tests); false with flightFailed() on a scenario the loop refuses.
  bool flyNow(const Scenario& scenario, std::uint64_t seed);

  [[nodiscard]] bool running() const { return job_ != nullptr; }
  [[nodiscard]] const FlightReplay* replay() const { return replay_.get(); }
  [[nodiscard]] double time() const { return time_s_; }
  [[nodiscard]] bool playing() const { return timer_.isActive(); }
  [[nodiscard]] double speed() const { return speed_; }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }

 public slots:
  // Stops the flight in the air (within a telemetry sample or a replanning); flightCancelled() follows and
  // the previous replay, if any, stays.
  void cancel();
  void play();
  void pause();
  void togglePlay();
  // Pauses and moves to the next telemetry sample.
  void step();
  void seek(double t_s);
  void setSpeed(double mission_s_per_wall_s);
  // Advances the clock by one tick at the current speed (what the timer does; public for tests).
  void tick();

 signals:
  void flightStarted();
  void flightReady();
  void flightFailed(const QString& problem);
  void flightCancelled();
  void timeChanged(double t_s);
  void playingChanged(bool playing);

 private:
  void launch(const Scenario& scenario, std::uint64_t seed);
  void onFlightDone();
  void accept(const FlightOutcome& outcome, const std::vector<int>& initial_route);

  std::shared_ptr<FlightJob> job_;  // the flight in the air (null when none is)
  std::thread thread_;              // runs job_; joined before the next and at the end
  std::optional<std::pair<Scenario, std::uint64_t>> queued_;  // asked for while job_ ran
  std::vector<int> pending_initial_route_;
  std::unique_ptr<FlightReplay> replay_;
  QTimer timer_;
  double time_s_ = 0.0;
  double speed_ = 5.0;
  std::uint64_t seed_ = 1;
};

}  // namespace pdm::station
