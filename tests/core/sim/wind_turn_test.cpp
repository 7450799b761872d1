// SPDX-License-Identifier: GPL-3.0-or-later
// The two roll-out solvers of a turn in wind (sim/wind_turn.h) find the same turn: on thousands of seeded
// geometries (winds up to 20 m/s, targets near and far, headings all round) the Newton solver agrees with
// the reference scan on whether a roll-out exists, and its angle, straight and ground speed agree to the
// reference's own convergence (regula falsi stops at a bracket of 1e-12 rad). And the leg planner flies the
// same segments with either.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mission/seeded_random.h"
#include "sim/leg_planner.h"
#include "sim/wind_turn.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

WindTurnInput randomTurn(SeededRandom& rng) {
  WindTurnInput in;
  const double v = 25.0 + 20.0 * rng.uniform01();
  const double bank = (10.0 + 30.0 * rng.uniform01()) * std::numbers::pi / 180.0;
  in.heading_rad = kTwoPi * rng.uniform01() - std::numbers::pi;
  in.rate_radps = 9.80665 * std::tan(bank) / v;
  in.horizontal_speed_mps = v * std::cos(0.2 * (rng.uniform01() - 0.5));
  in.radius_m = in.horizontal_speed_mps / in.rate_radps;
  const double w = 20.0 * rng.uniform01(), from = kTwoPi * rng.uniform01();
  in.wind = {w * std::cos(from), w * std::sin(from)};
  in.x_m = 2000.0 * (rng.uniform01() - 0.5);
  in.y_m = 2000.0 * (rng.uniform01() - 0.5);
  // Targets from inside the circle to far away.
  const double d = in.radius_m * (0.2 + 30.0 * rng.uniform01() * rng.uniform01()),
               a = kTwoPi * rng.uniform01();
  in.target_x_m = in.x_m + d * std::cos(a);
  in.target_y_m = in.y_m + d * std::sin(a);
  return in;
}

}  // namespace

TEST(WindTurn, NewtonSolverFindsTheReferenceRollOut) {
  SeededRandom rng(21);
  int found = 0, compared = 0;
  for (int i = 0; i < 20000; ++i) {
    const WindTurnInput in = randomTurn(rng);
    for (int sign : {+1, -1}) {
      const WindTurn ref = windTurnToward(in, sign, TurnSolver::Reference);
      const WindTurn fast = windTurnToward(in, sign, TurnSolver::Newton);
      ++compared;
      ASSERT_EQ(ref.found, fast.found) << "case " << i << " sign " << sign;
      if (!ref.found) continue;
      ++found;
      EXPECT_NEAR(fast.turn_rad, ref.turn_rad, 1e-9) << "case " << i << " sign " << sign;
      EXPECT_NEAR(fast.straight_m, ref.straight_m, 1e-6 * (1.0 + ref.straight_m)) << "case " << i;
      EXPECT_NEAR(fast.ground_speed_mps, ref.ground_speed_mps, 1e-9 * ref.ground_speed_mps) << "case " << i;
    }
  }
  EXPECT_GT(found, compared / 2);  // the comparison is not about empty answers
}

TEST(WindTurn, RollOutPointsTheGroundVelocityAtTheTarget) {
  SeededRandom rng(7);
  for (int i = 0; i < 2000; ++i) {
    const WindTurnInput in = randomTurn(rng);
    const WindTurn t = windTurnToward(in, +1, TurnSolver::Newton);
    if (!t.found) continue;
    const double psi = in.heading_rad + t.turn_rad, time = t.turn_rad / in.rate_radps;
    const double cx = in.x_m - in.radius_m * std::sin(in.heading_rad);
    const double cy = in.y_m + in.radius_m * std::cos(in.heading_rad);
    const double x = cx + in.radius_m * std::sin(psi) + in.wind.east_mps * time;
    const double y = cy - in.radius_m * std::cos(psi) + in.wind.north_mps * time;
    const double gx = in.horizontal_speed_mps * std::cos(psi) + in.wind.east_mps;
    const double gy = in.horizontal_speed_mps * std::sin(psi) + in.wind.north_mps;
    const double dx = in.target_x_m - x, dy = in.target_y_m - y;
    const double norm = std::hypot(dx, dy) * std::hypot(gx, gy);
    EXPECT_NEAR((gx * dy - gy * dx) / norm, 0.0, 1e-12) << "case " << i;
    EXPECT_GT(gx * dx + gy * dy, 0.0) << "case " << i;
    EXPECT_NEAR(t.straight_m, std::hypot(dx, dy), 1e-6) << "case " << i;
  }
}

TEST(WindTurn, LegPlannerFliesTheSameSegmentsWithEitherSolver) {
  const Scenario sc = test::bundledScenario("paper-10wp");
  const VehicleModel model(sc.vehicle, sc.home.alt_amsl_m);
  SeededRandom rng(3);
  int legs = 0;
  for (int i = 0; i < 300; ++i) {
    const WindVector wind{12.0 * (rng.uniform01() - 0.5), 12.0 * (rng.uniform01() - 0.5)};
    const LegPlanner ref(model, sc.home.alt_amsl_m, wind, TurnSolver::Reference);
    const LegPlanner fast(model, sc.home.alt_amsl_m, wind, TurnSolver::Newton);
    VehicleState s;
    s.x_m = 3000.0 * (rng.uniform01() - 0.5);
    s.y_m = 3000.0 * (rng.uniform01() - 0.5);
    s.z_m = 100.0 + 400.0 * rng.uniform01();
    s.heading_rad = kTwoPi * rng.uniform01();
    s.airspeed_mps = 30.0;
    s.drive = DriveConfig::healthy(sc.vehicle);
    const Waypoint& target = sc.waypoints[1 + static_cast<std::size_t>(i) % (sc.waypoints.size() - 1)];
    const LegPlan a = ref.plan(s, target), b = fast.plan(s, target);
    ASSERT_EQ(a.failure, b.failure) << "case " << i;
    ASSERT_EQ(a.segments.size(), b.segments.size()) << "case " << i;
    for (std::size_t k = 0; k < a.segments.size(); ++k) {
      EXPECT_EQ(a.segments[k].kind, b.segments[k].kind);
      EXPECT_EQ(a.segments[k].turn_sign, b.segments[k].turn_sign);
      EXPECT_NEAR(a.segments[k].duration_s, b.segments[k].duration_s, 1e-7) << "case " << i;
      EXPECT_NEAR(a.segments[k].gamma_rad, b.segments[k].gamma_rad, 1e-10) << "case " << i;
    }
    legs += a.ok() ? 1 : 0;
  }
  EXPECT_GT(legs, 200);
}

}  // namespace pdm
