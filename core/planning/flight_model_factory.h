// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The rung of the model ladder (mission/flight_model.h) a problem is planned on: the kinematic point when
// the scenario's vehicle is "kinematic" (planning/kinematic_model.h), else the simulator
// (planning/simulator_model.h). The one place that chooses; planners never do. Thread-safe.
#include <memory>

#include "mission/flight_model.h"
#include "mission/replanning_problem.h"

namespace pdm {

[[nodiscard]] std::shared_ptr<const FlightModel> makeFlightModel(
    std::shared_ptr<const ReplanningProblem> problem);

}  // namespace pdm
