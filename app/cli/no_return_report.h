// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The point of no return as `simulate --json` writes it (docs/formats.md#command-line): {"t_s", "x_m", "y_m"},
// {"always": true}, or null; and as one line for people.
#include <nlohmann/json.hpp>
#include <string>

#include "mission/point_of_no_return.h"

namespace pdm::cli {

[[nodiscard]] nlohmann::json pointOfNoReturnJson(const PointOfNoReturn& p);
// `rally` names the landing site when the search was toward a rally point instead of home.
[[nodiscard]] std::string pointOfNoReturnText(const PointOfNoReturn& p, const std::string& rally = {});

}  // namespace pdm::cli
