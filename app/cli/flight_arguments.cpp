// SPDX-License-Identifier: GPL-3.0-or-later
#include "flight_arguments.h"

#include <iostream>

#include "loop/flight_options_from_params.h"
#include "pdm/error.h"

namespace pdm::cli {

std::optional<FlightSetup> flightSetupOrReport(const FlightArgs& a, const Scenario& scenario,
                                               const char* command) {
  const std::string where = std::string("pdm ") + command + ": ";
  FlightSetup s;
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
  NamedValues params;
  for (const std::string& p : a.params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << where << "--param: expected NAME=VALUE, got '" << p << "'\n";
      return std::nullopt;
    }
    params.emplace_back(p.substr(0, eq), p.substr(eq + 1));
  }
  try {
    s.options = flightOptionsFromParams(scenario, a.planner, a.risk, params);
  } catch (const ConfigurationError& e) {
    // The message begins with the name: "--risk must be ...", "--param risk_aware must be ...".
    const std::string flag = e.where() == "planner" || e.where() == "risk" ? "--" : "--param ";
    std::cerr << where << flag << e.what() << "\n";
    return std::nullopt;
  }
  return s;
}

}  // namespace pdm::cli
