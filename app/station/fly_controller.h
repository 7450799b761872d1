// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Fly mode's flight job and replay clock: flies the mission once (flyMission, a pure function of the
// scenario and the seed) on a worker thread with QtConcurrent, then replays the recording on a QTimer at
// the chosen speed (mission seconds per wall second). Play, pause, step (one telemetry sample) and seek
// only move the replay time, so they are cheap and deterministic. GUI thread only; the worker gets copies.
#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <memory>

#include "flight_replay.h"
#include "loop/flight_runner.h"
#include "mission/scenario.h"

namespace pdm::station {

// The loop's options for a scenario as `pdm fly` sets them by default (planner beam at the scenario's risk,
// min(uncertainty.samples, 100) planning samples), with DM's band of every route recorded for the plots.
[[nodiscard]] FlightOptions stationFlightOptions(const Scenario& scenario);

class FlyController : public QObject {
  Q_OBJECT

 public:
  static constexpr int kTickMs = 50;

  explicit FlyController(QObject* parent = nullptr);
  ~FlyController() override;

  // Flies on a worker thread; flightReady() or flightFailed() follows. A running flight's result is dropped.
  void start(const Scenario& scenario, std::uint64_t seed);
  // Flies on this thread (the screenshot, tests); false with flightFailed() on a scenario the loop refuses.
  bool flyNow(const Scenario& scenario, std::uint64_t seed);

  [[nodiscard]] bool running() const { return watcher_.isRunning(); }
  [[nodiscard]] const FlightReplay* replay() const { return replay_.get(); }
  [[nodiscard]] double time() const { return time_s_; }
  [[nodiscard]] bool playing() const { return timer_.isActive(); }
  [[nodiscard]] double speed() const { return speed_; }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }

 public slots:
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
  void timeChanged(double t_s);
  void playingChanged(bool playing);

 private:
  struct Outcome {
    std::shared_ptr<const FlightResult> flight;
    QString error;
  };
  static Outcome fly(const Scenario& scenario, std::uint64_t seed);
  void accept(const Outcome& outcome, const std::vector<int>& initial_route);

  QFutureWatcher<Outcome> watcher_;
  std::vector<int> pending_initial_route_;
  std::unique_ptr<FlightReplay> replay_;
  QTimer timer_;
  double time_s_ = 0.0;
  double speed_ = 5.0;
  std::uint64_t seed_ = 1;
};

}  // namespace pdm::station
