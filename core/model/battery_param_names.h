// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The one table of battery parameter names (as in docs/simulator.md#battery-and-temperatures and docs/formats.md#command-line) with a
// pointer to the BatteryParams member and the range physics allows. File readers (`pdm battery --params`,
// scenario files) look names up here and check values with checkBatteryParam(); the table is immutable
// static data, safe from any thread. Values are SI, exactly as stored in BatteryParams.
#include <span>
#include <string>
#include <string_view>

#include "model/battery_params.h"

namespace pdm {

enum class ParamRange { Any, NonNegative, Positive };

struct BatteryParamName {
  std::string_view name;
  double BatteryParams::*member;
  ParamRange range;
  std::string_view unit;
};

// Every BatteryParams member, in declaration order.
[[nodiscard]] std::span<const BatteryParamName> batteryParamNames();
// nullptr when `name` is not a battery parameter (names are case-sensitive).
[[nodiscard]] const BatteryParamName* findBatteryParam(std::string_view name);
// The names joined by ", " for error messages.
[[nodiscard]] std::string batteryParamNameList();

// Empty when `value` is finite and within the entry's range, else a message naming the parameter.
[[nodiscard]] std::string checkBatteryParam(const BatteryParamName& entry, double value);
// Every entry checked, then the bulk capacitance C_b(SoC) must stay positive for SoC in [0, 1].
// Empty when the set is usable, else the first problem found.
[[nodiscard]] std::string checkBatteryParams(const BatteryParams& params);

}  // namespace pdm
