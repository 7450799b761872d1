// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A mission loaded from a `pdm-scenario` file (docs/formats.md section 1): the vehicle, the waypoints with
// their rewards, the initial route, the motor faults and the settings. An immutable value whose copies share
// one state (copying is cheap), safe to use from several threads at once. The replanning start (the initial
// route flown up to the fault) is computed on first use and then shared by every plan, prediction and
// simulation of the scenario.
#include <memory>
#include <string>
#include <vector>

#include "pdm/export.h"

namespace pdm::api {

struct ScenarioData;  // the library's own; not part of the API

struct Waypoint {
  int id = 0;
  std::string name;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;  // local frame: east, north, up from home
  double reward = 0.0;
};

class PDM_API Scenario {
 public:
  Scenario();  // empty: every function given it throws pdm::ConfigurationError
  explicit Scenario(std::shared_ptr<const ScenarioData> data);  // the library's constructor

  [[nodiscard]] bool empty() const noexcept { return !data_; }
  [[nodiscard]] std::string name() const;
  [[nodiscard]] std::vector<Waypoint> waypoints() const;
  [[nodiscard]] std::vector<int> initialRoute() const;
  [[nodiscard]] int faultCount() const;
  // simulation.mode is "stochastic": plans are risk-aware by default.
  [[nodiscard]] bool stochastic() const;
  [[nodiscard]] bool hasUncertainty() const;
  // The scenario as file text (keys in the documented order; loads back to an equal scenario).
  [[nodiscard]] std::string toJson() const;
  // Writes the file atomically; throws pdm::FileError (where(): the path).
  void save(const std::string& path) const;

  // The library's own state; throws pdm::ConfigurationError when empty.
  [[nodiscard]] const ScenarioData& data() const;

 private:
  std::shared_ptr<const ScenarioData> data_;
};

// Loads and validates a scenario file. Throws pdm::InputError listing every problem with its JSON pointer
// (the first is where()), e.g. "paper.json: /waypoints/3/airspeed_mps: must be > stall speed 18.2".
[[nodiscard]] PDM_API Scenario loadScenario(const std::string& path);
// The same from text; a vehicle file the text names is looked for relative to `base_dir`.
[[nodiscard]] PDM_API Scenario parseScenario(const std::string& json_text, const std::string& base_dir = ".");

}  // namespace pdm::api
