// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The energy stored in the battery's equivalent circuit (docs/simulator.md#battery-and-temperatures) at a state: the bulk
// capacitor's integral of V_b dq from empty (SoC 0) to q_b, plus the two RC pairs' q^2 / (2 C). Its drop
// over a flight is the energy the pack gave up: what it delivered at its terminals plus its own resistive
// heat. A state function, so the drops of consecutive legs add up exactly to the drop of the whole flight.
// Joules; pure, thread-safe.
#include "model/battery_model.h"

namespace pdm {

[[nodiscard]] double storedEnergyJ(const BatteryModel& battery, const BatteryState& state);

inline constexpr double kJoulesPerWattHour = 3600.0;

}  // namespace pdm
