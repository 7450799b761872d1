// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/uncertainty_preset.h"

namespace pdm {
namespace {

// The documented preset of `pdm bench risk` (scenarios/paper-10wp-uncertain.json), without its wind.
UncertaintySettings paperFault() {
  UncertaintySettings u;
  u.samples = 200;
  u.risk = 0.05;
  u.initial_state = {0.01, 0.5, 1.0};
  u.fault.efficiency_sigma = 0.03;
  u.battery = {0.02, 0.05};
  u.motor.heat_transfer_rel_sigma = 0.05;
  u.ambient.temp_sigma_c = 2.0;
  return u;
}

}  // namespace

std::string_view uncertaintyPresetName(UncertaintyPreset preset) {
  switch (preset) {
    case UncertaintyPreset::None: return "none";
    case UncertaintyPreset::PaperFault: return "paper-fault";
    case UncertaintyPreset::WindyDay: return "windy-day";
  }
  return "none";
}

Scenario withUncertaintyPreset(const Scenario& scenario, UncertaintyPreset preset) {
  Scenario s = scenario;
  Environment env = s.environment.value_or(Environment{});
  switch (preset) {
    case UncertaintyPreset::None:
      s.simulation.mode = SimulationMode::Deterministic;
      s.uncertainty.reset();
      env.wind.reset();
      break;
    case UncertaintyPreset::PaperFault:
      s.simulation.mode = SimulationMode::Stochastic;
      s.uncertainty = paperFault();
      env.wind.reset();
      break;
    case UncertaintyPreset::WindyDay: {
      s.simulation.mode = SimulationMode::Stochastic;
      UncertaintySettings u = paperFault();
      u.wind = {1.5, 20.0, 1.5, 30.0};
      s.uncertainty = u;
      env.wind = WindForecast{8.0, 270.0};
      break;
    }
  }
  if (env == Environment{})
    s.environment.reset();
  else
    s.environment = env;
  return s;
}

std::optional<UncertaintyPreset> uncertaintyPresetOf(const Scenario& scenario) {
  for (UncertaintyPreset p : kUncertaintyPresets)
    if (withUncertaintyPreset(scenario, p) == scenario) return p;
  return std::nullopt;
}

}  // namespace pdm
