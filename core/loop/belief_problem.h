// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The decision maker's view of the present (docs/mission_loop.md#dm-decisions): replanning problems built from the
// autopilot's navigation state (position, heading, airspeed, waypoints reached: what the autopilot knows)
// and the belief filter's particles (battery, temperatures, the vehicle's factors, the diagnosed fault),
// never from the truth's hidden values. The nominal problem carries the belief's weighted mean; each
// sample problem one particle, with its own mean wind and gust path drawn like any uncertainty sample.
// Pure functions.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "loop/belief_filter.h"
#include "loop/belief_particle.h"
#include "loop/fault_detector.h"
#include "mission/replanning_problem.h"
#include "mission/uncertainty_settings.h"
#include "uncertainty/sample_streams.h"

namespace pdm {

// What DM knows of the fault: the diagnosis, with the growth its prior expects.
struct KnownFault {
  FaultDiagnosis diagnosis;
  double growth_per_min = 0.0;
};

// `base`: DM's problem at take-off (its scenario holds no truth fault). `nav`: kinematics, visited, reward
// and time of the present. The nominal problem at `nav` with the weighted mean of the belief.
[[nodiscard]] std::shared_ptr<const ReplanningProblem> beliefNominalProblem(
    const ReplanningProblem& base, const VehicleState& nav, const BeliefFilter& belief,
    const std::optional<KnownFault>& fault);

// Sample `index` of stream (seed, stream): particle `p` at the nominal's start, with the stream's wind and
// gust path (its sigmas from `u`).
[[nodiscard]] std::shared_ptr<const ReplanningProblem> beliefSampleProblem(
    const ReplanningProblem& nominal, const UncertaintySettings& u, const BeliefParticle& p,
    std::uint64_t seed, SampleStream stream, std::uint64_t index);

}  // namespace pdm
