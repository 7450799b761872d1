// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target of the QGC WPL 110 .waypoints reader: any bytes give a result without crashing, hanging or
// leaking, and a mission that reads becomes a scenario the scenario loader checks (see import_check.h).
#include <cstddef>
#include <cstdint>

#include "fuzz_check.h"
#include "import_check.h"
#include "io/route_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pdm::fuzz::checkImport(pdm::parseWaypointsText(pdm::fuzz::asText(data, size)));
  return 0;
}
