// SPDX-License-Identifier: GPL-3.0-or-later
// pdm::api::fly: the rehearsed flight of `pdm fly` (app/cli/fly_command.cpp, flight_arguments.cpp).
#include "pdm/fly.h"

#include <algorithm>
#include <charconv>
#include <chrono>

#include "api/api_support.h"
#include "api/fly_report.h"
#include "api/scenario_data.h"
#include "loop/flight_runner.h"
#include "pdm/error.h"
#include "planning/planner_registry.h"

namespace pdm::api {
namespace {

long loopInteger(const std::string& name, const std::string& value, long max) {
  long v = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (value.empty() || ec != std::errc() || end != value.data() + value.size() || v < 1 || v > max)
    throw ConfigurationError(
        name + " must be an integer in [1, " + std::to_string(max) + "] (found '" + value + "')", name);
  return v;
}

// The flight options of `fly`: the decision maker's planner and risk, and `params` split between the
// planner and the loop's own (samples, band_samples, max_calls, latency, risk_aware).
FlightOptions flightOptions(const FlyRequest& req, const pdm::Scenario& scenario) {
  const PlannerRegistry registry = makePlannerRegistry();
  FlightOptions o;
  DecisionMakerOptions& dm = o.dm;
  dm.planner = req.planner.empty() ? "beam" : req.planner;
  if (!registry.find(dm.planner)) {
    std::string known;
    for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
    throw ConfigurationError("unknown planner '" + dm.planner + "' (available: " + known + ")", "planner");
  }
  dm.params = registry.paramsFor(dm.planner);
  const UncertaintySettings u = scenario.uncertainty.value_or(UncertaintySettings{});
  dm.risk = req.risk.value_or(u.risk);
  require(dm.risk > 0.0 && dm.risk < 1.0, "risk", "must be in (0, 1)");
  dm.samples = std::min(u.samples, 100);
  for (const auto& [name, value] : req.params) {
    if (name == "latency") {
      if (value != "wall")
        throw ConfigurationError("latency: the only value is 'wall' (mission-time latency is dm.latency_s)",
                                 "latency");
      o.latency_wall = true;
    } else if (name == "samples") {
      dm.samples = static_cast<int>(loopInteger(name, value, 1000000));
    } else if (name == "band_samples") {
      dm.band_samples = static_cast<int>(loopInteger(name, value, 1000000));
    } else if (name == "max_calls") {
      dm.max_calls = loopInteger(name, value, std::numeric_limits<long>::max());
    } else if (name == "risk_aware") {  // false: DM plans on the belief's mean alone (bench loop's mode)
      if (value != "true" && value != "false")
        throw ConfigurationError("risk_aware must be true or false (found '" + value + "')", "risk_aware");
      dm.risk_aware = value == "true";
    } else {
      dm.params.set(name, value);  // ConfigurationError, where(): the name
    }
  }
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
