// SPDX-License-Identifier: GPL-3.0-or-later
#include "fly_controller.h"

#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <exception>

#include "loop/flight_runner.h"
#include "parallel/worker_pool.h"
#include "planning/planner_registry.h"

namespace pdm::station {

FlightOptions stationFlightOptions(const Scenario& scenario) {
  FlightOptions o;
  o.dm.planner = "beam";
  o.dm.params = makePlannerRegistry().paramsFor(o.dm.planner);
  const UncertaintySettings u = scenario.uncertainty.value_or(UncertaintySettings{});
  o.dm.risk = u.risk;
  o.dm.samples = std::min(u.samples, 100);
  o.dm.threads = WorkerPool::hardwareThreads();
  o.record_bands = true;
  return o;
}

FlyController::FlyController(QObject* parent) : QObject(parent) {
  timer_.setInterval(kTickMs);
  connect(&timer_, &QTimer::timeout, this, &FlyController::tick);
  connect(&watcher_, &QFutureWatcher<Outcome>::finished, this,
          [this] { accept(watcher_.result(), pending_initial_route_); });
}

FlyController::~FlyController() {
  watcher_.waitForFinished();  // the worker holds only copies, but its result must not outlive us
}

FlyController::Outcome FlyController::fly(const Scenario& scenario, std::uint64_t seed) {
  try {
    return {std::make_shared<const FlightResult>(flyMission(scenario, seed, stationFlightOptions(scenario))),
            {}};
  } catch (const std::exception& e) {
    return {nullptr, QString::fromStdString(e.what())};
  }
}

void FlyController::start(const Scenario& scenario, std::uint64_t seed) {
  pause();
  // A flight still running cannot be cancelled (it takes seconds); the watcher stops watching it and its
  // result, computed on copies, is dropped.
  seed_ = seed;
  pending_initial_route_ = scenario.initial_route;
  emit flightStarted();
  watcher_.setFuture(QtConcurrent::run(&FlyController::fly, scenario, seed));
}

bool FlyController::flyNow(const Scenario& scenario, std::uint64_t seed) {
  pause();
  seed_ = seed;
  const Outcome outcome = fly(scenario, seed);
  accept(outcome, scenario.initial_route);
  return outcome.flight != nullptr;
}

void FlyController::accept(const Outcome& outcome, const std::vector<int>& initial_route) {
  if (!outcome.flight) {
    emit flightFailed(outcome.error);
    return;
  }
  replay_ = std::make_unique<FlightReplay>(outcome.flight, initial_route);
  time_s_ = 0.0;
  emit flightReady();
  emit timeChanged(time_s_);
}

void FlyController::play() {
  if (!replay_ || timer_.isActive()) return;
  if (time_s_ >= replay_->durationS()) seek(0.0);  // from the start again
  timer_.start();
  emit playingChanged(true);
}

void FlyController::pause() {
  if (!timer_.isActive()) return;
  timer_.stop();
  emit playingChanged(false);
}

void FlyController::togglePlay() {
  if (timer_.isActive())
    pause();
  else
    play();
}

void FlyController::step() {
  pause();
  if (replay_) seek(replay_->nextSampleTime(time_s_));
}

void FlyController::seek(double t_s) {
  if (!replay_) return;
  time_s_ = std::clamp(t_s, 0.0, replay_->durationS());
  emit timeChanged(time_s_);
}

void FlyController::setSpeed(double mission_s_per_wall_s) {
  if (mission_s_per_wall_s > 0.0) speed_ = mission_s_per_wall_s;
}

void FlyController::tick() {
  if (!replay_) return;
  seek(time_s_ + speed_ * kTickMs / 1000.0);
  if (time_s_ >= replay_->durationS()) pause();
}

}  // namespace pdm::station
