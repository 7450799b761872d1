// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One uncertainty sample as a replanning problem of its own (docs/uncertainty.md section 3): the nominal problem
// (the deterministic forecast up to the replanning point) with the sample's vehicle (battery capacity and
// resistance, motor cooling, ambient), mean wind, fault efficiency and growth, the belief's state offsets at
// the start, and its gust and process-noise paths on the 1 s grid from the start. The planners' evaluator,
// the bounds and the predictors use it like any problem. Pure functions; the result is immutable.
#include <cstdint>
#include <memory>

#include "mission/replanning_problem.h"
#include "mission/uncertainty_settings.h"
#include "uncertainty/sample_draw.h"
#include "uncertainty/sample_streams.h"

namespace pdm {

// The gusts and process noise of sample `index` from `origin_s` on; nullptr when the settings have neither.
[[nodiscard]] std::shared_ptr<const DisturbancePath> makeDisturbancePath(const UncertaintySettings& settings,
                                                                         double origin_s, std::uint64_t seed,
                                                                         SampleStream stream, std::uint64_t index);

// The vehicle of a draw: a pack of another capacity keeps its voltage curve and, through the compensation of
// the parallel factor, its resistances and time constants; the resistances then take their own factor; the
// ambient replaces the vehicle's. With a fitted cell (no LiPo scales) the draw multiplies the pack's health
// factors instead (docs/battery.md). (The heat-transfer factor goes to VehicleModel's constructor.)
[[nodiscard]] VehicleParams sampleVehicle(VehicleParams nominal, double capacity_scale, double resistance_scale,
                                          double ambient_c);

// With the nominal draw and no path, the result flies exactly as `nominal`.
[[nodiscard]] std::shared_ptr<const ReplanningProblem> makeSampleProblem(
    const ReplanningProblem& nominal, const SampleDraw& draw, std::shared_ptr<const DisturbancePath> path);

// The problem of flying the initial route from take-off (for `pdm predict --initial`): the nominal problem
// with its start moved to the mission start and every fault still ahead.
[[nodiscard]] std::shared_ptr<const ReplanningProblem> takeOffProblem(const ReplanningProblem& nominal);

}  // namespace pdm
