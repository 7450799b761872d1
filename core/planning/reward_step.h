// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Whole rewards make bounds sharper: a sum of rewards that are all whole multiples of some step is itself one,
// so an upper bound on such a sum may be rounded down to the step (after allowing 1e-6 of it for the
// rounding of an LP). Used by the bounds that sum rewards (planning/kinematic_bounds.h,
// planning/mission_upper_bound.h). Pure functions.
#include <vector>

namespace pdm {

// The greatest common divisor of rewards that are all whole numbers up to 1e9; 0 otherwise (or all 0).
[[nodiscard]] double wholeRewardStep(const std::vector<double>& rewards);

// `bound` rounded down to a multiple of `step` (unchanged when step <= 0 or the bound is not finite).
[[nodiscard]] double roundDownToStep(double bound, double step);

}  // namespace pdm
