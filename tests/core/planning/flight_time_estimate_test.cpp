// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/flight_time_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_scenarios.h"

namespace pdm {
namespace {

const ReplanningProblem& paper10() {
  static const auto problem = buildReplanningProblem(test::bundledScenario("paper-10wp"));
  return *problem;
}

}  // namespace

TEST(FlightTimeEstimate, LegIsStraightLineOverTheTargetsAirspeed) {
  const ReplanningProblem& p = paper10();
  const FlightTimeEstimate t(p);
  const Waypoint& w2 = p.waypoint(2);
  const Waypoint& w4 = p.waypoint(4);
  EXPECT_NEAR(t.legTime(2, 4),
              std::hypot(w4.x_m - w2.x_m, w4.y_m - w2.y_m, w4.z_m - w2.z_m) / w4.airspeed_mps, 1e-9);
  EXPECT_NEAR(t.legTime(FlightTimeEstimate::kStartId, 4),
              std::hypot(w4.x_m - p.start.x_m, w4.y_m - p.start.y_m, w4.z_m - p.start.z_m) / w4.airspeed_mps,
              1e-9);
  EXPECT_DOUBLE_EQ(t.legTime(2, 999), 0.0);  // unknown id
  EXPECT_DOUBLE_EQ(t.routeTime({}), t.legTime(FlightTimeEstimate::kStartId, p.home_id));
  EXPECT_DOUBLE_EQ(t.routeTime({4, 8}),
                   t.legTime(FlightTimeEstimate::kStartId, 4) + t.legTime(4, 8) + t.legTime(8, p.home_id));
}

}  // namespace pdm
