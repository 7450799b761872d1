// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/aerodynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/atmosphere.h"
#include "model/vehicle_model.h"
#include "support/test_scenarios.h"

namespace pdm {

TEST(Aerodynamics, LevelFlightLiftEqualsWeight) {
  const Scenario s = test::bundledScenario("paper-10wp");
  const Aerodynamics aero(s.vehicle);
  const AeroForces f = aero.forces({30.0, 0.0, 0.0, 100.0});
  EXPECT_NEAR(f.lift_n, s.vehicle.mass_kg * kGravity_mps2, 1e-9);
  EXPECT_NEAR(f.alpha_rad, f.cl / (2.0 * std::numbers::pi), 1e-15);   // thin airfoil, eq 6
}

TEST(Aerodynamics, TurnNeedsLiftOverCosBank) {
  const Scenario s = test::bundledScenario("paper-10wp");
  const Aerodynamics aero(s.vehicle);
  const double bank = 30.0 * std::numbers::pi / 180.0;
  const AeroForces level = aero.forces({30.0, 0.0, 0.0, 0.0});
  const AeroForces turn = aero.forces({30.0, 0.0, bank, 0.0});
  EXPECT_NEAR(turn.lift_n, level.lift_n / std::cos(bank), 1e-9);   // eq 11
  EXPECT_GT(turn.drag_n, level.drag_n);                             // more induced drag
}

TEST(Aerodynamics, DragPolarHasInducedAndProfileParts) {
  const Scenario s = test::bundledScenario("paper-10wp");
  const Aerodynamics aero(s.vehicle);
  const AeroForces f = aero.forces({35.0, 0.0, 0.0, 0.0});
  const double ar = s.vehicle.aspectRatio();
  const double induced = f.cl * f.cl / (std::numbers::pi * s.vehicle.span_efficiency * ar);
  const double profile = s.vehicle.profile_drag.cd(f.alpha_rad, f.reynolds);
  EXPECT_NEAR(f.cd, profile + s.vehicle.airframe_cd0 + induced, 1e-12);   // eq 5
  EXPECT_NEAR(f.drag_n, 0.5 * f.density_kgpm3 * 35.0 * 35.0 * s.vehicle.wing_area_m2 * f.cd, 1e-9);
}

TEST(Aerodynamics, StallSpeedGrowsInTurns) {
  const Scenario s = test::bundledScenario("paper-10wp");
  const Aerodynamics aero(s.vehicle);
  const double rho = isaAtmosphere(0.0).density_kgpm3;
  const double level = aero.stallSpeed(rho);
  EXPECT_NEAR(level,
              std::sqrt(2.0 * s.vehicle.mass_kg * kGravity_mps2 / (rho * s.vehicle.wing_area_m2 * s.vehicle.cl_max)),
              1e-12);
  EXPECT_NEAR(aero.stallSpeed(rho, std::numbers::pi / 3.0), level * std::sqrt(2.0), 1e-9);
}

TEST(Aerodynamics, TurnRadiusMatchesEquation10ForLevelTurns) {
  // eq 10 with eq 11 at gamma = 0: r = v^2 m / (L sin(phi)) = v^2 / (g tan(phi)).
  const double v = 30.0, phi = 20.0 * std::numbers::pi / 180.0, m = 15.0;
  const double lift = m * kGravity_mps2 / std::cos(phi);
  EXPECT_NEAR(Aerodynamics::turnRadius(v, phi, 0.0), v * v * m / (lift * std::sin(phi)), 1e-9);
}

TEST(VehicleModel, SteadyLevelFlightNeedsThrustEqualToDrag) {
  const Scenario s = test::bundledScenario("paper-10wp");
  const VehicleModel model(s.vehicle, s.home.alt_amsl_m);
  const FlightCondition fc{30.0, 0.0, 0.0, 200.0};
  EXPECT_DOUBLE_EQ(model.thrustRequired(fc, 0.0), model.aero().forces(fc).drag_n);
  const FlightCondition climb{30.0, 0.1, 0.0, 200.0};
  EXPECT_NEAR(model.thrustRequired(climb, 0.0),
              model.aero().forces(climb).drag_n + s.vehicle.mass_kg * kGravity_mps2 * std::sin(0.1), 1e-9);
}

}  // namespace pdm
