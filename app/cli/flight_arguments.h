// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The arguments `pdm fly` and `pdm campaign` share (docs/formats.md#flights-and-campaigns): --planner
// (default beam), --risk, --seed, and --param NAME=VALUE, which sets a planner parameter or one of the
// loop's own:
// `samples=K` (DM's planning samples, default min(uncertainty.samples, 100)), `band_samples=N` (the
// deviation band's, default 500), `latency=wall` (the planner's wall time as the latency: not reproducible),
// `max_calls=N` (a simulator-call budget per replanning), `risk_aware=false` (DM plans on the belief's mean
// alone: `pdm bench loop`'s deterministic planner). Turned into FlightOptions by the reading the API's fly
// shares (loop/flight_options_from_params.h), with every problem reported on stderr naming the flag.
#include <optional>
#include <string>
#include <vector>

#include "loop/flight_runner.h"
#include "mission/scenario.h"

namespace pdm::cli {

struct FlightArgs {
  std::string planner;
  std::optional<double> risk;
  std::optional<std::string> seed;
  std::vector<std::string> params;
};

struct FlightSetup {
  FlightOptions options;
  std::uint64_t seed = 1;
};

// nullopt after printing "pdm COMMAND: --flag: problem" on stderr.
std::optional<FlightSetup> flightSetupOrReport(const FlightArgs& a, const Scenario& scenario,
                                               const char* command);

}  // namespace pdm::cli
