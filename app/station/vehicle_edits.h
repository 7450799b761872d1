// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the Vehicle page shows and changes, Qt-free: one row per entry of a pdm-vehicle file (name,
// description, every parameter of the file's table with its unit and source, the battery cell inline or as
// the file it names), and the edits of one row's value or source, each checked against the file format's
// range for that entry. Stateless functions over VehicleParams values, thread-safe.
#include <optional>
#include <string>
#include <vector>

#include "model/vehicle_params.h"

namespace pdm::station {

struct VehicleRow {
  enum class Kind { Name, Description, Parameter, CellParameter, CellFile };
  Kind kind = Kind::Parameter;
  std::string key;    // the file's key ("mass_kg", "battery_cell/Rs", ...)
  std::string value;  // as shown: a number in the file's unit, text, or a path
  std::string unit;
  std::string source;  // the file's one-line source or reason
  bool value_editable = true;
  bool source_editable = true;
};

// In file order: name, description, the parameters, then the cell (its parameters, or the file it names
// followed by that file's parameters, read-only).
[[nodiscard]] std::vector<VehicleRow> vehicleRows(const VehicleParams& vehicle);

// Sets row `key` to `text`: a number for parameters (empty text clears an optional one such as
// cells_parallel). Returns the reason when the text is not a number or is out of the file's range.
[[nodiscard]] std::optional<std::string> setVehicleValue(VehicleParams& vehicle, const std::string& key,
                                                         const std::string& text);
void setVehicleSource(VehicleParams& vehicle, const std::string& key, const std::string& text);

}  // namespace pdm::station
