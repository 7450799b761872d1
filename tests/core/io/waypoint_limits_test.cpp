// SPDX-License-Identifier: GPL-3.0-or-later
// The plausibility warnings of io/waypoint_limits.h on the bundled edge540: values the loader accepts that
// the aircraft cannot fly as planned. The thresholds come from the vehicle's own parameters and the ISA, so
// the tests derive them the same way instead of writing numbers down.
#include "io/waypoint_limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "io/bundled_vehicles.h"
#include "model/atmosphere.h"
#include "model/battery_energy.h"
#include "model/battery_model.h"

namespace pdm {
namespace {

VehicleParams bundledEdge540() {
  return *bundledVehicle("edge540");
}

Waypoint at(double z_m, double airspeed_mps, double bank_deg = 20.0) {
  Waypoint w;
  w.id = 2;
  w.x_m = 1000.0;
  w.y_m = 1000.0;
  w.z_m = z_m;
  w.airspeed_mps = airspeed_mps;
  w.bank_deg = bank_deg;
  return w;
}

bool has(const std::vector<WaypointWarning>& ws, WaypointWarning::Kind kind) {
  for (const WaypointWarning& w : ws)
    if (w.kind == kind) return true;
  return false;
}

TEST(WaypointWarnings, ThePaperMissionHasNone) {
  const VehicleParams v = bundledEdge540();
  for (double z : {0.0, 450.0, 1000.0})
    for (double speed : {25.0, 31.7, 45.0}) EXPECT_TRUE(waypointWarnings(v, 3.0, at(z, speed)).empty()) << z;
}

// The case: 15000 m for a 16 kg electric aircraft. At 45 m/s the wing still holds level flight and
// the 20 degree turn there (C_L about 1.0), so the loader accepts it; the climb alone does not fit the pack.
TEST(WaypointWarnings, FifteenKilometresIsOutOfReachOfThePack) {
  const VehicleParams v = bundledEdge540();
  const Waypoint w = at(15000.0, 45.0);
  ASSERT_TRUE(waypointAirspeedWindow(v, 3.0 + w.z_m).aboveStall(w.airspeed_mps));
  const auto warnings = waypointWarnings(v, 3.0, w);
  ASSERT_TRUE(has(warnings, WaypointWarning::Kind::ClimbEnergy));
  EXPECT_EQ(warnings.front().key, "z_m");
  EXPECT_NE(warnings.front().message.find("15000 m above home"), std::string::npos)
      << warnings.front().message;
}

TEST(WaypointWarnings, TheClimbWarningStartsWhereMgzThroughTheDriveExceedsThePack) {
  const VehicleParams v = bundledEdge540();
  const BatteryModel pack(v.packParams());
  const double pack_j = storedEnergyJ(pack, pack.initialState(v.initial_soc));
  const double chain = v.eta_p_max * v.eta_m_nominal * v.eta_t;
  const double ceiling_m = pack_j * chain / (v.mass_kg * kGravity_mps2);
  ASSERT_GT(ceiling_m, 1000.0);  // far above any paper waypoint
  ASSERT_LT(ceiling_m, 15000.0);
  // A fast airspeed keeps the turn clear of stall at both heights.
  EXPECT_FALSE(has(waypointWarnings(v, 0.0, at(0.99 * ceiling_m, 60.0)), WaypointWarning::Kind::ClimbEnergy));
  EXPECT_TRUE(has(waypointWarnings(v, 0.0, at(1.01 * ceiling_m, 60.0)), WaypointWarning::Kind::ClimbEnergy));
  // A heavier aircraft with the same pack reaches less high.
  VehicleParams heavy = v;
  heavy.mass_kg *= 2.0;
  EXPECT_TRUE(
      has(waypointWarnings(heavy, 0.0, at(0.6 * ceiling_m, 60.0)), WaypointWarning::Kind::ClimbEnergy));
}

// Level flight passes the loader's stall rule, the banked turn needs n = 1 / cos(bank) times the lift.
TEST(WaypointWarnings, ATurnThatStallsInThinAirWarnsOnTheAirspeed) {
  const VehicleParams v = bundledEdge540();
  const double z = 6000.0;
  const double rho = isaAtmosphere(z).density_kgpm3;
  const double level_stall = std::sqrt(2.0 * v.mass_kg * kGravity_mps2 / (rho * v.wing_area_m2 * v.cl_max));
  const double bank = 50.0;
  const double turn_stall = level_stall / std::sqrt(std::cos(bank * std::numbers::pi / 180.0));
  const double between = 0.5 * (level_stall + turn_stall);
  const auto warnings = waypointWarnings(v, 0.0, at(z, between, bank));
  ASSERT_TRUE(has(warnings, WaypointWarning::Kind::TurnStall));
  EXPECT_EQ(warnings.front().key, "airspeed_mps");
  EXPECT_NE(warnings.front().message.find("C_L,max 1.20"), std::string::npos) << warnings.front().message;
  EXPECT_FALSE(
      has(waypointWarnings(v, 0.0, at(z, 1.02 * turn_stall, bank)), WaypointWarning::Kind::TurnStall));
  // The same airspeed and bank at sea level, where the air is dense enough.
  EXPECT_FALSE(has(waypointWarnings(v, 0.0, at(0.0, between, bank)), WaypointWarning::Kind::TurnStall));
}

TEST(WaypointWarnings, ValuesTheLoaderRefusesGetNoWarning) {
  const VehicleParams v = bundledEdge540();
  EXPECT_TRUE(waypointWarnings(v, 0.0, at(25000.0, 45.0)).empty());  // above the z limit: an error instead
  EXPECT_TRUE(waypointWarnings(v, 0.0, at(500.0, 5.0)).empty());     // below level stall: an error instead
}

// Above 11 km the loader's stall rule used to see 11 km's air: 30 m/s at 15 km passed although the level
// stall speed there is 35 m/s (docs/formats.md makes that an error).
TEST(WaypointLimits, TheStallRuleSeesTheStratosphere) {
  const VehicleParams v = bundledEdge540();
  const AirspeedWindow window = waypointAirspeedWindow(v, 15000.0);
  EXPECT_GT(window.stall_mps, 34.0);
  EXPECT_FALSE(window.aboveStall(30.0));
}

}  // namespace
}  // namespace pdm
