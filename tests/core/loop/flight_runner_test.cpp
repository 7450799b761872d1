// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/flight_runner.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "loop/flight_log.h"
#include "support/fast_flight_options.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

// The flights use a small DM so the tests stay fast (test::fastFlightOptions): few planning and band
// samples (the band's 1st-99th percentiles from 200 samples rest on two samples beyond each; the flights
// below only need it to be a band).

TEST(FlightRunner, SameSeedSameFlightLog) {
  const Scenario sc = test::bundledScenario("paper-10wp-uncertain");
  FlightOptions one = test::fastFlightOptions();
  one.dm.threads = 1;
  const FlightResult a = flyMission(sc, 5, one);
  const FlightResult b = flyMission(sc, 5, test::fastFlightOptions());  // and whatever the thread count
  ASSERT_FALSE(a.events.empty());
  EXPECT_EQ(flightLogLines(a.events), flightLogLines(b.events));
  EXPECT_TRUE(a.events == b.events);
  EXPECT_EQ(a.outcome, b.outcome);
  const FlightResult c = flyMission(sc, 6, test::fastFlightOptions());
  EXPECT_NE(flightLogLines(a.events), flightLogLines(c.events)) << "another seed is another truth";
}

TEST(FlightRunner, AStopRequestedCancelsTheFlight) {
  const Scenario sc = test::bundledScenario("paper-10wp-uncertain");
  FlightOptions o = test::fastFlightOptions();
  const StopCondition cancel = o.stop;  // a copy shares the flag, as the station's Cancel holds one
  cancel.requestStop();
  EXPECT_THROW((void)flyMission(sc, 1, o), FlightCancelled);
}

TEST(FlightRunner, DetectsTheFaultAndReplansOnIt) {
  const Scenario sc = test::bundledScenario("paper-10wp-uncertain");
  const FlightResult r = flyMission(sc, 1, test::fastFlightOptions());
  ASSERT_EQ(r.faults.size(), 1u);
  ASSERT_FALSE(r.detections.empty());
  EXPECT_EQ(r.detections.front().motor, 2);
  EXPECT_EQ(r.false_alarms, 0);
  ASSERT_TRUE(r.detection_delay_s.has_value());
  EXPECT_GE(*r.detection_delay_s, 0.0);
  EXPECT_LE(*r.detection_delay_s, 10.0);
  ASSERT_FALSE(r.replans.empty());
  EXPECT_EQ(r.replans.front().reason, ReplanReason::FaultDetected);
  EXPECT_EQ(r.replans.front().route.back(), 1);
  // The log is in time order and names the events.
  double last = -1.0;
  bool onset = false, detection = false, replan = false, end = false;
  for (const std::string& line : flightLogLines(r.events)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_GE(j.at("t_s").get<double>(), last - 1e-9) << line;
    last = j.at("t_s").get<double>();
    const std::string type = j.at("type");
    onset |= type == "fault_onset";
    detection |= type == "detection";
    replan |= type == "replan";
    end |= type == "landed" || type == "failure";
    EXPECT_EQ(j.count("planner_wall_s"), 0u) << "no wall-clock value in the log";
  }
  EXPECT_TRUE(onset && detection && replan && end);
}

TEST(FlightRunner, HealthyFlightNeverTriggersDxNorReplans) {
  Scenario sc = test::bundledScenario("paper-10wp-uncertain");
  sc.faults.clear();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const FlightResult r = flyMission(sc, seed, test::fastFlightOptions());
    EXPECT_TRUE(r.detections.empty()) << "seed " << seed;
    EXPECT_TRUE(r.replans.empty()) << "seed " << seed;
    EXPECT_EQ(r.outcome, MissionOutcome::home()) << "seed " << seed;
    // The prior's SoC sigma is 0.01 at take-off; a filter that learnt nothing from the voltage would keep
    // about that error and more as the capacity spread (2 %) grows with the charge drawn.
    EXPECT_LT(r.soc_rmse, 0.01) << "seed " << seed;
  }
}

TEST(FlightRunner, OpenLoopReplansOnceAtTheOnset) {
  const Scenario sc = test::bundledScenario("paper-10wp-uncertain");
  FlightOptions o = test::fastFlightOptions();
  o.open_loop = true;
  const FlightResult r = flyMission(sc, 1, o);
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_TRUE(r.detections.empty());
  EXPECT_LE(r.replans.front().t_s - r.faults.front().onset_s, 1.0);  // the first sample after the onset
}

}  // namespace
}  // namespace pdm
