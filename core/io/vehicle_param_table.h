// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The one list of the parameters of a `pdm-vehicle` file: for each, its key (the struct member's name), its
// unit string, the member it fills and its physically sensible range. Reader, writer (and any parameter
// form) iterate these tables, so a parameter is added in one place. Immutable static data, thread-safe.
#include <span>
#include <string_view>

#include "io/value_range.h"
#include "model/battery_params.h"
#include "model/vehicle_params.h"

namespace pdm {

struct VehicleParamSpec {
  std::string_view name;
  std::string_view unit;
  double VehicleParams::*real = nullptr;  // exactly one of real and integer is set
  int VehicleParams::*integer = nullptr;
  ValueRange range;
  bool optional = false;  // may be absent (value 0 then; written only when set)
};

struct CellParamSpec {
  std::string_view name;
  std::string_view unit;
  double BatteryParams::*member;
  ValueRange range;
};

// Entries of "parameters", in file order.
std::span<const VehicleParamSpec> vehicleParamSpecs();
// Entries of "battery_cell", in file order.
std::span<const CellParamSpec> cellParamSpecs();

}  // namespace pdm
