// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reads the optional scenario blocks of docs/formats.md#uncertainty-wind-and-the-mission-loop-scenario-keys — `environment`, `uncertainty`, `sensors`, `dm`
// and the loop's `truth` — against their ranges, reporting each problem under its JSON pointer. Part of the scenario reader;
// stateless, thread-safe.
#include "io/json_object_reader.h"
#include "mission/scenario.h"

namespace pdm {

void readEnvironment(JsonObjectReader& root, Scenario& s);
void readUncertainty(JsonObjectReader& root, Scenario& s);
void readSensors(JsonObjectReader& root, Scenario& s);
void readDm(JsonObjectReader& root, Scenario& s);
// `truth`: {"battery": {"capacity_rel", "resistance_rel"}, "motor": {"heat_transfer_rel"}}, each in (-1, 1].
void readTruth(JsonObjectReader& root, Scenario& s);

}  // namespace pdm
