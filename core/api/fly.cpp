// SPDX-License-Identifier: GPL-3.0-or-later
// pdm::api::fly: the rehearsed flight of `pdm fly` (app/cli/fly_command.cpp, flight_arguments.cpp).
#include "pdm/fly.h"

#include <chrono>

#include "api/api_support.h"
#include "api/fly_report.h"
#include "api/scenario_data.h"
#include "loop/flight_options_from_params.h"
#include "loop/flight_runner.h"
#include "pdm/error.h"

namespace pdm::api {
namespace {

// The flight options of `fly`: the decision maker's planner, risk and parameters as `pdm fly` reads them
// (loop/flight_options_from_params.h), then the threads and what to record.
FlightOptions flightOptions(const FlyRequest& req, const pdm::Scenario& scenario) {
  FlightOptions o = flightOptionsFromParams(scenario, req.planner, req.risk,
                                            NamedValues(req.params.begin(), req.params.end()));
  DecisionMakerOptions& dm = o.dm;
  require(req.threads >= 0, "threads", "must be >= 0 (0: the machine's)");
  dm.threads = threadsOr(req.threads);
  o.record_log = req.log;
  o.record_telemetry = req.telemetry;
  return o;
}

}  // namespace

FlyReport fly(const FlyRequest& req) {
  const pdm::Scenario& scenario = req.scenario.data().scenario;
  if (scenario.kinematic)  // a point with a length budget (docs/formats.md): it can be planned, not flown
    throw ConfigurationError("the kinematic vehicle has no physics to fly or predict (plan it instead)",
                             "/vehicle");
  FlightOptions options = flightOptions(req, scenario);
  const std::uint64_t seed = req.seed.value_or(scenario.simulation.seed);
  const StopBridge cancel(req.stop, options.stop.control());
  const auto started = std::chrono::steady_clock::now();
  FlightResult r;
  try {
    r = flyMission(scenario, seed, options);
  } catch (const FlightCancelled&) {
    throw Cancelled("the flight was cancelled");
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return flyReport(r, wall_s);
}

}  // namespace pdm::api
