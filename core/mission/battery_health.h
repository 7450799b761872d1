// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The scenario's `battery_health` (docs/battery.md, docs/battery.md): the state of the pack being flown
// against the vehicle's pack as built, from an aging forecast and per-cycle fits. Applied to the pack after
// its scaling: qMax, CMax and Cbp0..Cbp3 x capacity_fraction, Rs, Rcp0 and Rcp1 x resistance_factor. A plain
// value type.

namespace pdm {

struct BatteryHealth {
  double capacity_fraction = 1.0;   // in (0, 1.5]
  double resistance_factor = 1.0;   // in [0.5, 5]
  bool operator==(const BatteryHealth&) const = default;
};

}  // namespace pdm
