// SPDX-License-Identifier: GPL-3.0-or-later
#include "flight_arguments.h"

#include <algorithm>
#include <iostream>

#include "planning/planner_registry.h"

namespace pdm::cli {
namespace {

std::optional<long> positiveInteger(const std::string& text) {
  try {
    std::size_t used = 0;
    const long v = std::stol(text, &used);
    if (used == text.size() && v >= 1) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace

std::optional<FlightSetup> flightSetupOrReport(const FlightArgs& a, const Scenario& scenario,
                                               const char* command) {
  const std::string where = std::string("pdm ") + command + ": ";
  const PlannerRegistry registry = makePlannerRegistry();
  FlightSetup s;
  DecisionMakerOptions& dm = s.options.dm;
  dm.planner = a.planner.empty() ? "beam" : a.planner;
  if (!registry.find(dm.planner)) {
    std::string known;
    for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
    std::cerr << where << "--planner: unknown planner '" << dm.planner << "' (available: " << known << ")\n";
    return std::nullopt;
  }
  dm.params = registry.paramsFor(dm.planner);
  const UncertaintySettings u = scenario.uncertainty.value_or(UncertaintySettings{});
  dm.risk = a.risk.value_or(u.risk);
  if (!(dm.risk > 0.0 && dm.risk < 1.0)) {
    std::cerr << where << "--risk: must be in (0, 1)\n";
    return std::nullopt;
  }
  dm.samples = std::min(u.samples, 100);
  s.seed = scenario.simulation.seed;
  if (a.seed) {
    try {
      std::size_t used = 0;
      s.seed = std::stoull(*a.seed, &used);
      if (used != a.seed->size() || a.seed->front() == '-') throw std::invalid_argument("seed");
    } catch (const std::exception&) {
      std::cerr << where << "--seed: must be a non-negative integer (found '" << *a.seed << "')\n";
      return std::nullopt;
    }
  }
  for (const std::string& p : a.params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << where << "--param: expected NAME=VALUE, got '" << p << "'\n";
      return std::nullopt;
    }
    const std::string name = p.substr(0, eq), value = p.substr(eq + 1);
    if (name == "latency") {
      if (value != "wall") {
        std::cerr << where
                  << "--param latency: the only value is 'wall' (mission-time latency is dm.latency_s)\n";
        return std::nullopt;
      }
      s.options.latency_wall = true;
    } else if (name == "risk_aware") {
      // false: DM plans on the belief's mean alone, no chance constraint (bench loop's deterministic
      // planner); the deviation bands are still predicted on band_samples belief samples.
      if (value != "true" && value != "false") {
        std::cerr << where << "--param risk_aware: must be true or false (found '" << value << "')\n";
        return std::nullopt;
      }
      dm.risk_aware = value == "true";
    } else if (name == "samples" || name == "band_samples" || name == "max_calls") {
      const auto v = positiveInteger(value);
      if (!v || (name != "max_calls" && *v > 1000000)) {
        std::cerr << where << "--param " << name << ": must be an integer in [1, 1000000] (found '" << value
                  << "')\n";
        return std::nullopt;
      }
      if (name == "samples") dm.samples = static_cast<int>(*v);
      if (name == "band_samples") dm.band_samples = static_cast<int>(*v);
      if (name == "max_calls") dm.max_calls = *v;
    } else {
      try {
        dm.params.set(name, value);
      } catch (const ConfigurationError& e) {
        std::cerr << where << "--param: " << e.what() << " (planner " << dm.planner << ")\n";
        return std::nullopt;
      }
    }
  }
  return s;
}

}  // namespace pdm::cli
