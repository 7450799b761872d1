// SPDX-License-Identifier: GPL-3.0-or-later
#include "flight_job.h"

#include <algorithm>
#include <exception>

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

FlightOutcome flyForStation(const Scenario& scenario, std::uint64_t seed, const StopCondition& stop) {
  FlightOptions options = stationFlightOptions(scenario);
  options.stop = stop;
  try {
    return {std::make_shared<const FlightResult>(flyMission(scenario, seed, options)), {}};
  } catch (const FlightCancelled&) {
    return {nullptr, {}, true};
  } catch (const std::exception& e) {
    return {nullptr, QString::fromStdString(e.what())};
  }
}

FlightJob::FlightJob(const Scenario& scenario, std::uint64_t seed) : seed_(seed) {
  const std::lock_guard lock(mutex_);
  scenario_ = scenario;
}

void FlightJob::run() {
  std::optional<Scenario> scenario;
  {
    const std::lock_guard lock(mutex_);
    scenario.swap(scenario_);
  }
  std::optional<FlightOutcome> outcome;
  if (scenario) outcome = flyForStation(*scenario, seed_, stop_);
  const std::lock_guard lock(mutex_);
  outcome_ = std::move(outcome);
  done_ = true;
}

bool FlightJob::done() {
  const std::lock_guard lock(mutex_);
  return done_;
}

std::optional<FlightOutcome> FlightJob::take() {
  const std::lock_guard lock(mutex_);
  std::optional<FlightOutcome> out;
  out.swap(outcome_);
  return out;
}

}  // namespace pdm::station
