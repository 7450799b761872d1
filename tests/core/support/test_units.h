// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Angles for tests: one degree in radians. Here once, so that no two test files define it (the test
// targets are unity builds: docs/development.md).
#include <numbers>

namespace pdm::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace pdm::test
