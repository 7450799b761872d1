// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The station's uncertainty presets (docs/uncertainty.md section 1; docs/uncertainty.md): none (the paper's
// deterministic mode), the paper's fault uncertain (the preset of scenarios/paper-10wp-uncertain.json in
// calm air: the fault's surviving efficiency, the battery, the motor cooling and the state at the fault),
// and a windy day (the same plus 8 m/s from the west with gusts). Applying one sets the `simulation.mode`,
// `environment.wind` and `uncertainty` blocks of a scenario and nothing else. Pure functions.
#include <optional>
#include <string_view>

#include "mission/scenario.h"

namespace pdm {

enum class UncertaintyPreset { None, PaperFault, WindyDay };
inline constexpr UncertaintyPreset kUncertaintyPresets[] = {UncertaintyPreset::None, UncertaintyPreset::PaperFault,
                                                            UncertaintyPreset::WindyDay};

[[nodiscard]] std::string_view uncertaintyPresetName(UncertaintyPreset preset);  // "none", "paper-fault", ...
// The scenario with the preset's blocks (the rest unchanged).
[[nodiscard]] Scenario withUncertaintyPreset(const Scenario& scenario, UncertaintyPreset preset);
// The preset whose blocks the scenario has exactly; nullopt for any other (a scenario's own settings).
[[nodiscard]] std::optional<UncertaintyPreset> uncertaintyPresetOf(const Scenario& scenario);

}  // namespace pdm
