// SPDX-License-Identifier: GPL-3.0-or-later
// The deviation trigger in flight (issue 11, item 6): tests/data/loop/capacity-15pct.json is paper-10's
// uncertain preset without a fault whose truth battery has 15 % less capacity than the belief expects
// (the prior's capacity sigma is 2 %: a 7.5 sigma surprise). Flown as planned it runs out of charge before
// home; the trigger sees the SoC estimate leave the stored band and replans in time. On
// capacity-matching.json (the truth's capacity as expected) it never fires.
#include <gtest/gtest.h>

#include "io/scenario_io.h"
#include "loop/flight_runner.h"
#include "support/fast_flight_options.h"

namespace pdm {
namespace {

Scenario loopScenario(const std::string& name) {
  const ScenarioLoadResult r = loadScenarioFile(std::string(PDM_TEST_DATA_DIR) + "/loop/" + name);
  EXPECT_TRUE(r.ok()) << name;
  return r.ok() ? *r.scenario : Scenario{};
}

TEST(DeviationReplanning, LessCapacityThanBelievedReplansBeforeTheBatteryRunsOut) {
  Scenario sc = loopScenario("capacity-15pct.json");
  for (std::uint64_t seed : {1u, 2u}) {
    // Without the trigger (it would need a billion samples outside) the planned route ends in discharge.
    Scenario untriggered = sc;
    DmSettings off = sc.dm.value_or(DmSettings{});
    off.deviation_samples = 1000000000;
    untriggered.dm = off;
    const FlightResult blind = flyMission(untriggered, seed, test::fastFlightOptions());
    ASSERT_EQ(blind.outcome, MissionOutcome::failed(FailureReason::EndOfDischarge)) << "seed " << seed;
    EXPECT_TRUE(blind.replans.empty());

    const FlightResult r = flyMission(sc, seed, test::fastFlightOptions());
    ASSERT_FALSE(r.replans.empty()) << "seed " << seed;
    EXPECT_EQ(r.replans.front().reason, ReplanReason::Deviation);
    EXPECT_LT(r.replans.front().t_s, blind.duration_s - 300.0) << "with time left to act";
    EXPECT_EQ(r.outcome, MissionOutcome::home()) << "seed " << seed;
    EXPECT_TRUE(r.detections.empty()) << "a small battery is no motor fault";
  }
}

TEST(DeviationReplanning, AMatchingBatteryNeverTriggers) {
  const Scenario sc = loopScenario("capacity-matching.json");
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const FlightResult r = flyMission(sc, seed, test::fastFlightOptions());
    EXPECT_TRUE(r.replans.empty()) << "seed " << seed << ": "
                                   << (r.replans.empty() ? "" : replanReasonName(r.replans.front().reason));
    EXPECT_EQ(r.outcome, MissionOutcome::home()) << "seed " << seed;
  }
}

}  // namespace
}  // namespace pdm
