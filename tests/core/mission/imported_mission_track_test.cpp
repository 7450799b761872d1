// SPDX-License-Identifier: GPL-3.0-or-later
// QGroundControl's own test mission MissionPlanner.waypoints (tests/data/qgc, five waypoints within 200 m
// of home) imported as `pdm import` does: the Edge 540's turns of about 280 m radius take the predicted
// track far from the straight legs between the waypoints, which is why the map draws the track.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/mission_import.h"
#include "mission/mission_flight.h"
#include "mission/point_of_no_return.h"
#include "mission/route_prediction.h"

namespace pdm {
namespace {

double distanceToSegment(double px, double py, const Waypoint& a, const Waypoint& b) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((px - a.x_m) * dx + (py - a.y_m) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(px - a.x_m - t * dx, py - a.y_m - t * dy);
}

TEST(ImportedMissionTrack, QgcsTestMissionFliesFarOffItsStraightLegs) {
  MissionImportOptions options;
  const MissionImportResult imported =
      importMissionFile(std::string(PDM_TEST_DATA_DIR) + "/qgc/MissionPlanner.waypoints", options);
  ASSERT_TRUE(imported.ok()) << (imported.problems().empty() ? "" : imported.problems().front());
  const Scenario& sc = *imported.scenario;
  ASSERT_EQ(sc.waypoints.size(), 6u) << "home and five waypoints";
  for (const Waypoint& w : sc.waypoints) EXPECT_LT(std::hypot(w.x_m, w.y_m), 200.0) << "waypoint " << w.id;

  const auto problem = buildReplanningProblem(sc);
  ASSERT_FALSE(problem->fault_occurred)
      << "the file has no fault: the whole mission is planned from take-off";
  std::vector<int> route(sc.initial_route.begin() + 1, sc.initial_route.end());
  const RoutePrediction p = predictRoute(*problem, route);
  ASSERT_TRUE(p.outcome.ok()) << failureReasonName(p.outcome.failure);
  double farthest = 0.0;
  for (const TrajectorySample& s : p.trajectory.samples) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < sc.initial_route.size(); ++i)
      nearest = std::min(nearest, distanceToSegment(s.x_m, s.y_m, *sc.findWaypoint(sc.initial_route[i - 1]),
                                                    *sc.findWaypoint(sc.initial_route[i])));
    farthest = std::max(farthest, nearest);
  }
  EXPECT_GT(farthest, 250.0) << "a turn of about 280 m radius around a 200 m mission";
}

}  // namespace
}  // namespace pdm
