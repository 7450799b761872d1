// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Stable, human-readable JSON text for pdm files: 2-space indent, keys in insertion order, and a container
// kept on one line when it holds only scalars (a waypoint, a parameter) or fits in the line width.
// Stateless functions, safe to call from any thread.
#include <nlohmann/json.hpp>

#include <string>

namespace pdm {

// Text of j ending in a newline; invalid UTF-8 in strings is replaced, never thrown.
std::string prettyJson(const nlohmann::ordered_json& j);

// A number for writing: integral values as JSON integers ("x_m": 500), others in shortest round-trip form.
nlohmann::ordered_json jsonNumber(double v);

}  // namespace pdm
