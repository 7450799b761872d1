// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/flight_options_from_params.h"

#include <gtest/gtest.h>

#include "pdm/error.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

// The name a ConfigurationError points at, or "" when nothing was thrown.
std::string refusedAt(const Scenario& s, const std::string& planner, std::optional<double> risk,
                      const NamedValues& params) {
  try {
    (void)flightOptionsFromParams(s, planner, risk, params);
  } catch (const ConfigurationError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(e.where(), 0), 0u) << e.what();  // the message begins with it
    return e.where();
  }
  return "";
}

}  // namespace

TEST(FlightOptionsFromParams, DefaultsComeFromTheScenario) {
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  const FlightOptions o = flightOptionsFromParams(s, "", std::nullopt, {});
  EXPECT_EQ(o.dm.planner, "beam");
  EXPECT_DOUBLE_EQ(o.dm.risk, s.uncertainty->risk);
  EXPECT_EQ(o.dm.samples, std::min(s.uncertainty->samples, 100));
  EXPECT_TRUE(o.dm.risk_aware);
  EXPECT_FALSE(o.latency_wall);
}

TEST(FlightOptionsFromParams, TheLoopsOwnNamesAreSplitFromThePlannersParameters) {
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  const FlightOptions o = flightOptionsFromParams(s, "beam", 0.1,
                                                  {{"samples", "7"},
                                                   {"band_samples", "50"},
                                                   {"max_calls", "900"},
                                                   {"risk_aware", "false"},
                                                   {"latency", "wall"},
                                                   {"max_width", "8"}});
  EXPECT_DOUBLE_EQ(o.dm.risk, 0.1);
  EXPECT_EQ(o.dm.samples, 7);
  EXPECT_EQ(o.dm.band_samples, 50);
  EXPECT_EQ(o.dm.max_calls, 900);
  EXPECT_FALSE(o.dm.risk_aware);
  EXPECT_TRUE(o.latency_wall);
  EXPECT_EQ(o.dm.params.getInt("max_width"), 8);
}

TEST(FlightOptionsFromParams, EveryBadValueIsRefusedNamingIt) {
  const Scenario s = test::bundledScenario("paper-10wp-uncertain");
  EXPECT_EQ(refusedAt(s, "nosuch", std::nullopt, {}), "planner");
  EXPECT_EQ(refusedAt(s, "", 1.0, {}), "risk");
  EXPECT_EQ(refusedAt(s, "", 0.0, {}), "risk");
  EXPECT_EQ(refusedAt(s, "", std::nullopt, {{"samples", "0"}}), "samples");
  EXPECT_EQ(refusedAt(s, "", std::nullopt, {{"band_samples", "2000000"}}), "band_samples");
  EXPECT_EQ(refusedAt(s, "", std::nullopt, {{"max_calls", "x"}}), "max_calls");
  EXPECT_EQ(refusedAt(s, "", std::nullopt, {{"risk_aware", "no"}}), "risk_aware");
  EXPECT_EQ(refusedAt(s, "", std::nullopt, {{"latency", "cpu"}}), "latency");
  EXPECT_EQ(refusedAt(s, "", std::nullopt, {{"max_width", "-1"}}), "max_width");
  EXPECT_EQ(refusedAt(s, "", std::nullopt, {{"nosuch", "1"}}), "nosuch");
  EXPECT_EQ(refusedAt(s, "", std::nullopt, {{"samples", "12"}}), "");
}

}  // namespace pdm
