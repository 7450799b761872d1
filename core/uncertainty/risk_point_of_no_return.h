// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The point of no return under uncertainty (issue 14, "the same at the chosen risk level"): each of N
// samples of the planning stream has its own point of no return along the route (mission/point_of_no_return.h),
// t_i (-inf: never, +inf: always). A direct return started at time t gets home on the samples with t <= t_i,
// so it gets home with probability >= 1 - risk up to the risk-quantile of the t_i: that time is the point of
// no return at that risk. Its position is where the nominal (deterministic) flight is then. A pure
// function; the samples run on the core's worker pool.
#include <cstdint>
#include <memory>
#include <vector>

#include "mission/point_of_no_return.h"
#include "mission/replanning_problem.h"
#include "mission/uncertainty_settings.h"
#include "uncertainty/sample_streams.h"

namespace pdm {

struct RiskNoReturnOptions {
  int samples = 100;
  std::uint64_t seed = 1;
  SampleStream stream = SampleStream::Planning;
  double risk = 0.05;
  int threads = 1;
};

// Searched from problem.start along `route` (ids after it, ending at home). `direct_returns` is the total
// over the samples.
[[nodiscard]] PointOfNoReturn pointOfNoReturnAtRisk(const std::shared_ptr<const ReplanningProblem>& nominal,
                                                    const UncertaintySettings& settings,
                                                    const std::vector<int>& route,
                                                    const RiskNoReturnOptions& options);

}  // namespace pdm
