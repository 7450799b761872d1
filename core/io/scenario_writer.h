// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A Scenario as a JSON object with the keys in docs/formats.md order; scenario_io turns it into text.
// Stateless, thread-safe.
#include <nlohmann/json.hpp>

#include "mission/scenario.h"

namespace pdm {

nlohmann::ordered_json scenarioToJson(const Scenario& scenario);

}  // namespace pdm
