// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The scenario keys of the kinematic vehicle (docs/formats.md#the-kinematic-vehicle-and-the-orienteering-literatures-files): `planning.distance`,
// `planning.budget` and `planning.end_id`, read against their rules with every problem under its JSON
// pointer, the rules a kinematic scenario keeps (no faults, uncertainty, wind or mission loop; the initial
// route ends at end_id), and their JSON. Part of the scenario reader and writer; stateless, thread-safe.
#include <nlohmann/json.hpp>

#include "io/json_object_reader.h"
#include "mission/scenario.h"

namespace pdm {

// The value of "vehicle" that selects the kinematic rung (also as {"model": "kinematic"}).
inline constexpr const char* kKinematicVehicleName = "kinematic";

// Reads the kinematic keys of the `planning` object into s.kinematic (set when the vehicle is kinematic);
// without a kinematic vehicle each of them is an error.
void readKinematicPlanning(JsonObjectReader& planning, Scenario& s);
// Once the whole file is read: the checks that span several blocks (the planning block itself missing,
// end_id defined, the initial route's end, blocks a point cannot have).
void checkKinematicScenario(JsonObjectReader& root, const nlohmann::json& j, const Scenario& s);

// `distance`, `budget` and `end_id` for the planning object of a kinematic scenario.
void addKinematicPlanningJson(const KinematicSettings& k, std::size_t waypoints,
                              nlohmann::ordered_json& planning);

}  // namespace pdm
