// SPDX-License-Identifier: GPL-3.0-or-later
#include "fly_controller.h"

#include <algorithm>

namespace pdm::station {

FlyController::FlyController(QObject* parent) : QObject(parent) {
  timer_.setInterval(kTickMs);
  connect(&timer_, &QTimer::timeout, this, &FlyController::tick);
}

FlyController::~FlyController() {
  if (job_) job_->cancel();               // closing the window does not wait for the flight's end
  if (thread_.joinable()) thread_.join();  // the job holds only copies, but it reports to us
}

void FlyController::start(const Scenario& scenario, std::uint64_t seed) {
  pause();
  seed_ = seed;
  pending_initial_route_ = scenario.initial_route;
  emit flightStarted();
  if (job_) {
    job_->cancel();
    queued_.emplace(scenario, seed);  // flies once the running one has stopped
    return;
  }
  launch(scenario, seed);
}

void FlyController::launch(const Scenario& scenario, std::uint64_t seed) {
  if (thread_.joinable()) thread_.join();  // finished: it reported
  job_ = std::make_shared<FlightJob>(scenario, seed);
  // A thread of our own: its start and join order the hand-over for ThreadSanitizer.
  thread_ = std::thread([this, job = job_] {
    job->run();
    QMetaObject::invokeMethod(this, &FlyController::onFlightDone, Qt::QueuedConnection);
  });
}

void FlyController::cancel() {
  if (!job_) return;
  job_->cancel();
  queued_.reset();
}

void FlyController::onFlightDone() {
  if (!job_ || !job_->done()) return;
  const std::optional<FlightOutcome> outcome = job_->take();
  job_.reset();
  if (queued_) {
    auto [scenario, seed] = std::move(*queued_);
    queued_.reset();
    launch(scenario, seed);
    return;
  }
  if (outcome && outcome->cancelled) {
    if (replay_) seed_ = replay_->flight().seed;  // the replay shown is the previous flight
    emit flightCancelled();
    return;
  }
  if (outcome) accept(*outcome, pending_initial_route_);
}

bool FlyController::flyNow(const Scenario& scenario, std::uint64_t seed) {
  pause();
  seed_ = seed;
  const FlightOutcome outcome = flyForStation(scenario, seed);
  accept(outcome, scenario.initial_route);
  return outcome.flight != nullptr;
}

void FlyController::accept(const FlightOutcome& outcome, const std::vector<int>& initial_route) {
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
