// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target of the scenario reader (docs/formats.md#scenario-files-pdm-scenario-version-1, and every block added to it): any bytes give a
// result without crashing, hanging or leaking, and a scenario that loads writes text that loads back to an
// equal scenario. Vehicle paths resolve from tests/data/io, so the seeds that name a vehicle file work.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.h"
#include "io/scenario_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path base_dir = PDM_FUZZ_BASE_DIR;
  const pdm::ScenarioLoadResult loaded = pdm::parseScenarioText(pdm::fuzz::asText(data, size), base_dir);
  if (loaded.scenario.has_value() != loaded.issues.empty())
    pdm::fuzz::fail("a scenario is set exactly when there is no issue");
  if (!loaded.ok()) return 0;
  const pdm::ScenarioLoadResult again =
      pdm::parseScenarioText(pdm::writeScenarioText(*loaded.scenario), base_dir);
  if (!again.ok()) pdm::fuzz::fail("a loaded scenario, written, does not load back");
  if (!(*again.scenario == *loaded.scenario))
    pdm::fuzz::fail("a loaded scenario, written, loads back different");
  return 0;
}
