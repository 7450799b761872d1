// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Writes the optional scenario blocks of docs/formats.md#uncertainty-wind-and-the-mission-loop-scenario-keys (`environment`, `uncertainty`, `sensors`,
// `dm`) in the key order of the format, every key with its value so that a saved file shows what can be
// set. Part of the scenario writer; pure functions.
#include <nlohmann/json.hpp>

#include "mission/scenario.h"

namespace pdm {

[[nodiscard]] nlohmann::ordered_json environmentJson(const Environment& e);
[[nodiscard]] nlohmann::ordered_json uncertaintyJson(const UncertaintySettings& u);
[[nodiscard]] nlohmann::ordered_json sensorsJson(const SensorSettings& s);
[[nodiscard]] nlohmann::ordered_json dmJson(const DmSettings& d);
[[nodiscard]] nlohmann::ordered_json truthJson(const TruthSettings& t);  // only the values given

}  // namespace pdm
