// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target of the pdm-vehicle reader: any bytes give a result without crashing, hanging or leaking, and a
// vehicle that loads writes text that loads back to equal parameters.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.h"
#include "io/vehicle_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const pdm::VehicleLoadResult loaded = pdm::parseVehicleText(pdm::fuzz::asText(data, size));
  if (loaded.vehicle.has_value() != loaded.issues.empty())
    pdm::fuzz::fail("a vehicle is set exactly when there is no issue");
  if (!loaded.ok()) return 0;
  const pdm::VehicleLoadResult again = pdm::parseVehicleText(pdm::writeVehicleText(*loaded.vehicle));
  if (!again.ok()) pdm::fuzz::fail("a loaded vehicle, written, does not load back");
  if (!(*again.vehicle == *loaded.vehicle))
    pdm::fuzz::fail("a loaded vehicle, written, loads back different");
  return 0;
}
