// SPDX-License-Identifier: GPL-3.0-or-later
#include "pdm/scenario.h"

#include "api/scenario_data.h"
#include "io/scenario_io.h"
#include "pdm/error.h"

namespace pdm::api {
namespace {

Scenario fromLoad(ScenarioLoadResult r, const std::string& source) {
  if (!r.ok()) {
    std::vector<InputIssue> issues;
    for (const LoadIssue& i : r.issues) issues.push_back({i.path, i.message});
    throw InputError(source, std::move(issues));
  }
  return Scenario(std::make_shared<const ScenarioData>(std::move(*r.scenario)));
}

}  // namespace

std::shared_ptr<const ReplanningProblem> ScenarioData::problem() const {
  std::call_once(once_, [this] { problem_ = buildReplanningProblem(scenario); });
  return problem_;
}

Scenario::Scenario() = default;
Scenario::Scenario(std::shared_ptr<const ScenarioData> data) : data_(std::move(data)) {}

const ScenarioData& Scenario::data() const {
  if (!data_)
    throw ConfigurationError("the scenario is empty (load one with pdm::api::loadScenario)", "scenario");
  return *data_;
}

std::string Scenario::name() const {
  return data().scenario.name;
}

std::vector<Waypoint> Scenario::waypoints() const {
  std::vector<Waypoint> out;
  for (const pdm::Waypoint& w : data().scenario.waypoints)
    out.push_back({w.id, w.name, w.x_m, w.y_m, w.z_m, w.reward});
  return out;
}

std::vector<int> Scenario::initialRoute() const {
  return data().scenario.initial_route;
}
int Scenario::faultCount() const {
  return static_cast<int>(data().scenario.faults.size());
}
bool Scenario::stochastic() const {
  return data().scenario.simulation.mode == SimulationMode::Stochastic;
}
bool Scenario::hasUncertainty() const {
  return data().scenario.uncertainty.has_value();
}
std::string Scenario::toJson() const {
  return writeScenarioText(data().scenario);
}
void Scenario::save(const std::string& path) const {
  saveScenarioFile(data().scenario, path);
}

Scenario loadScenario(const std::string& path) {
  return fromLoad(loadScenarioFile(path), path);
}

Scenario parseScenario(const std::string& json_text, const std::string& base_dir) {
  return fromLoad(parseScenarioText(json_text, base_dir), "");
}

}  // namespace pdm::api
