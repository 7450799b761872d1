// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/flight_model_factory.h"

#include "planning/kinematic_model.h"
#include "planning/simulator_model.h"

namespace pdm {

std::shared_ptr<const FlightModel> makeFlightModel(std::shared_ptr<const ReplanningProblem> problem) {
  if (problem->scenario.kinematic) return std::make_shared<KinematicModel>(std::move(problem));
  return std::make_shared<SimulatorModel>(std::move(problem));
}

}  // namespace pdm
