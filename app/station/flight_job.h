// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One background flight of the Fly mode (flyMission on copies of the scenario and the seed): the inputs and
// the outcome cross between the GUI thread and the controller's flight thread through this mutex-guarded
// object, which ThreadSanitizer can see (QtConcurrent's result store hands over behind Qt's own mutex,
// which it cannot). Shared by the controller and its thread; any thread.
#include <QString>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>

#include "loop/flight_runner.h"
#include "mission/scenario.h"

namespace pdm::station {

struct FlightOutcome {
  std::shared_ptr<const FlightResult> flight;  // null when the loop refused the scenario or it was cancelled
  QString error;
  bool cancelled = false;
};

// The loop's options for a scenario as `pdm fly` sets them by default (planner beam at the scenario's risk,
// min(uncertainty.samples, 100) planning samples), with DM's band of every route recorded for the plots.
[[nodiscard]] FlightOptions stationFlightOptions(const Scenario& scenario);

// Flies the mission on this thread; a scenario the loop refuses gives its message instead of a flight, and
// a request of `stop` (from any thread) gives a cancelled outcome.
[[nodiscard]] FlightOutcome flyForStation(const Scenario& scenario, std::uint64_t seed,
                                          const StopCondition& stop = {});

class FlightJob {
 public:
  FlightJob(const Scenario& scenario, std::uint64_t seed);
  // The flight thread: flies from the inputs and keeps the outcome.
  void run();
  // Any thread: stops the flight at its next telemetry sample (or its replanning); run() then keeps a
  // cancelled outcome.
  void cancel() const { stop_.requestStop(); }
  // Any thread: run() has finished.
  [[nodiscard]] bool done();
  // Any thread, after run(): the outcome (nullopt before, or once taken).
  [[nodiscard]] std::optional<FlightOutcome> take();

 private:
  std::mutex mutex_;
  std::optional<Scenario> scenario_;  // guarded by mutex_
  std::uint64_t seed_;
  StopCondition stop_;  // its flag is atomic and shared with the flight's copies
  std::optional<FlightOutcome> outcome_;  // guarded by mutex_
  bool done_ = false;                     // guarded by mutex_
};

}  // namespace pdm::station
