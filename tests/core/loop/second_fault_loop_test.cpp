// SPDX-License-Identifier: GPL-3.0-or-later
// The mission loop with two faults (docs/mission_loop.md, "A second fault"): a second fault of the failed
// motor is detected too and replanned on; a fault of the other motor leaves no drive, so the flight fails
// with `thrust` at its onset; a single fault is detected once, the second stage never alarming on it.
#include <gtest/gtest.h>

#include "loop/flight_runner.h"
#include "mission/replanning_problem.h"
#include "support/fast_flight_options.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

// paper-10wp-uncertain with a second fault `after_s` after the first one's onset.
Scenario withSecondFault(int motor, double efficiency, double after_s, double* onset_s) {
  Scenario sc = test::bundledScenario("paper-10wp-uncertain");
  MotorFault f;
  f.motor = motor;
  f.efficiency = efficiency;
  f.onset.kind = FaultOnset::Kind::Time;
  f.onset.time_s = buildReplanningProblem(sc)->fault_time_s + after_s;
  *onset_s = f.onset.time_s;
  sc.faults.push_back(f);
  return sc;
}

}  // namespace

TEST(SecondFaultLoop, ASecondFaultOfTheFailedMotorIsDetectedAndReplannedOn) {
  double onset = 0.0;
  const Scenario sc = withSecondFault(2, 0.3, 120.0, &onset);
  const FlightResult r = flyMission(sc, 1, test::fastFlightOptions());
  ASSERT_GE(r.detections.size(), 2u);
  EXPECT_EQ(r.false_alarms, 0);
  const DetectionRecord& second = r.detections[1];
  EXPECT_EQ(second.motor, 2);
  EXPECT_FALSE(second.false_alarm);
  EXPECT_GE(second.t_s, onset);
  EXPECT_LE(second.t_s, onset + 10.0) << "a drop from 0.4 to 0.3 is 1/3 more current: many sigmas at once";
  // The composed drive is the lower efficiency; DX's estimates were within 0.002 on single faults
  // (docs/mission_loop.md), and the second estimate rests on as many samples.
  EXPECT_NEAR(second.efficiency_estimate, 0.3, 0.01);
  int on_faults = 0;
  for (const auto& replan : r.replans)
    if (replan.reason == ReplanReason::FaultDetected) ++on_faults;
  EXPECT_GE(on_faults, 2);
}

TEST(SecondFaultLoop, AFaultOfTheOtherMotorLeavesNoDriveAndTheFlightFailsAtItsOnset) {
  double onset = 0.0;
  const Scenario sc = withSecondFault(1, 0.6, 120.0, &onset);
  const FlightResult r = flyMission(sc, 1, test::fastFlightOptions());
  EXPECT_EQ(r.outcome, MissionOutcome::failed(FailureReason::Thrust));
  EXPECT_NEAR(r.duration_s, onset, 1e-6);
  EXPECT_EQ(r.detections.size(), 1u) << "nothing flies long enough to show the second fault";
}

TEST(SecondFaultLoop, ASingleFaultIsDetectedExactlyOnce) {
  const Scenario sc = test::bundledScenario("paper-10wp-uncertain");
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const FlightResult r = flyMission(sc, seed, test::fastFlightOptions());
    EXPECT_EQ(r.detections.size(), 1u) << "seed " << seed << ": the second stage raised no alarm";
    EXPECT_EQ(r.false_alarms, 0) << "seed " << seed;
  }
}

}  // namespace pdm
