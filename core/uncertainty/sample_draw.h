// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One draw of every scalar uncertain quantity (docs/uncertainty.md section 1): the belief's state offsets, the
// fault's efficiency and growth, battery and cooling factors, the mean wind and the ambient. The expected
// values form the nominal draw, which reproduces the deterministic flight exactly. Plain data.
#include <vector>

#include "mission/environment.h"

namespace pdm {

struct SampleDraw {
  double soc_offset = 0.0;            // added to the SoC at the sample's start
  double battery_temp_offset_k = 0.0;
  double motor1_temp_offset_k = 0.0;
  double motor2_temp_offset_k = 0.0;
  std::vector<double> fault_efficiency;      // per scenario fault: the surviving efficiency
  std::vector<double> fault_growth_per_min;  // per scenario fault
  double capacity_scale = 1.0;        // of the pack's charge
  double resistance_scale = 1.0;      // of the pack's resistances
  double heat_transfer_scale = 1.0;   // of the motors' h
  WindForecast wind;                  // the sample's mean wind
  double ambient_c = 20.0;
  bool operator==(const SampleDraw&) const = default;
};

}  // namespace pdm
