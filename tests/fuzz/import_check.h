// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The rest of an import after a mission file parsed, as importMissionFile does it without a file on disk:
// the scenario built from the file is written and read back by the scenario loader. Whether the loader
// accepts it depends on the values (a refusal is a result); what must hold is that an accepted scenario
// reads back equal. Header-only; the bundled vehicle is parsed once per process.
#include "fuzz_check.h"
#include "io/bundled_vehicles.h"
#include "io/route_import.h"
#include "io/scenario_io.h"

namespace pdm::fuzz {

inline void checkImport(const RouteImportResult& imported) {
  if (!imported.ok()) return;
  static const VehicleParams vehicle = *bundledVehicle("edge540");
  ScenarioFromImportOptions options;
  options.name = "fuzz";
  options.vehicle = vehicle;
  const Scenario scenario = scenarioFromImport(imported, options);
  const ScenarioLoadResult check = parseScenarioText(writeScenarioText(scenario), {});
  if (check.ok() && !(*check.scenario == scenario))
    fail("an imported scenario the loader accepts reads back different");
}

}  // namespace pdm::fuzz
