// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/fault_detector.h"

#include <gtest/gtest.h>

#include <optional>

#include "loop/belief_filter.h"
#include "loop/sensor_model.h"
#include "loop/truth_vehicle.h"
#include "mission/mission_flight.h"
#include "support/test_scenarios.h"
#include "uncertainty/sample_problem.h"

namespace pdm {
namespace {

struct DetectorRun {
  std::optional<FaultDiagnosis> diagnosis;
  double onset_s = -1.0;
  int samples = 0;
};

// Flies the initial route of `sc` as the truth of `seed` and feeds its telemetry to a fresh detector.
DetectorRun runDetector(const Scenario& sc, std::uint64_t seed) {
  const SensorSettings sensors = sc.sensors.value_or(SensorSettings{});
  TruthVehicle truth(sc, seed, sensors.rate_hz);
  const SensorModel sensor(sensors, seed);
  FaultDetector dx(missionVehicle(sc), sensors.current_sigma_a);
  DetectorRun r;
  if (!truth.faults().empty()) r.onset_s = truth.faults().front().onset_s;
  std::vector<TruthSample> samples;
  std::vector<TruthEvent> events;
  for (long k = 0; !truth.ended() && !r.diagnosis; ++k) {
    samples.clear();
    truth.advanceTo(static_cast<double>(k) / sensors.rate_hz, samples, events);
    for (const TruthSample& s : samples) {
      ++r.samples;
      if (auto d = dx.update(sensor.measure(s))) {
        r.diagnosis = d;
        break;
      }
    }
  }
  return r;
}

// A healthy flight never triggers DX: with k = 2 and h = 10 (in sigmas) the in-control run length is far
// beyond a flight, so any alarm here is a residual the model gets wrong, not noise. Ten seeds, each the whole
// mission (about 1,000 samples at 1 Hz).
TEST(FaultDetector, HealthyFlightNeverTriggers) {
  Scenario sc = test::bundledScenario("paper-10wp-uncertain");
  sc.faults.clear();
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const DetectorRun r = runDetector(sc, seed);
    EXPECT_FALSE(r.diagnosis.has_value()) << "seed " << seed << " alarm at t = " << r.diagnosis->t_s;
    EXPECT_GT(r.samples, 300) << "seed " << seed;
  }
}

TEST(FaultDetector, SeededFaultIsDetectedAndIsolatedToTheRightMotor) {
  for (int motor : {1, 2}) {
    Scenario sc = test::bundledScenario("paper-10wp-uncertain");
    sc.faults.front().motor = motor;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const DetectorRun r = runDetector(sc, seed);
      ASSERT_TRUE(r.diagnosis.has_value()) << "motor " << motor << " seed " << seed;
      EXPECT_EQ(r.diagnosis->motor, motor) << "seed " << seed;
      EXPECT_GE(r.diagnosis->t_s, r.onset_s);
      EXPECT_LE(r.diagnosis->t_s - r.onset_s, 10.0) << "the issue's target: within 10 s at 1 Hz";
      // The paper's fault: motor fully off (magnitude 1), surviving efficiency 0.4. Both estimates average
      // the n >= 3 samples since the change point; with 0.2 A of noise on ~15 A currents noise alone moves
      // them by about 0.4 x 0.2 / (15 sqrt 3) = 0.003 (efficiency) and 0.2 / (15 sqrt 3) = 0.008 (magnitude),
      // so these tolerances (6 sd and more) would catch a biased estimator, not noise.
      EXPECT_NEAR(r.diagnosis->magnitude_estimate, 1.0, 0.05);
      EXPECT_NEAR(r.diagnosis->efficiency_estimate, 0.4, 0.02);
    }
  }
}

// DX's efficiency estimate is no further from the truth than the standard error the belief gives it
// (BeliefFilter::estimateStandardError): over ten seeds of the paper's fault (0.4), the mean of
// z^2 = ((estimate - 0.4) / se)^2 stays below 2.05, the 97.5 % quantile of chi^2(10) / 10 that an honest
// standard error meets. A standard error half the true one would give about 4: the belief would then be
// overconfident and every route after the fault would plan on a spread the estimate does not have.
TEST(FaultDetector, TheEfficiencyEstimateIsWithinTheBeliefsStandardError) {
  Scenario sc = test::bundledScenario("paper-10wp-uncertain");
  const SensorSettings sensors = sc.sensors.value_or(SensorSettings{});
  Scenario takeoff_scenario = sc;
  takeoff_scenario.faults.clear();
  const auto takeoff = takeOffProblem(*buildReplanningProblem(takeoff_scenario));
  const BeliefFilter belief(*takeoff, *sc.uncertainty, sensors, 1);
  double z2 = 0.0;
  constexpr int kSeeds = 10;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const DetectorRun r = runDetector(sc, seed);
    ASSERT_TRUE(r.diagnosis.has_value()) << "seed " << seed;
    ASSERT_GE(r.diagnosis->efficiency_samples, 1) << "seed " << seed;
    const double se = belief.estimateStandardError(*r.diagnosis);
    ASSERT_GT(se, 0.0) << "seed " << seed;
    const double z = (r.diagnosis->efficiency_estimate - 0.4) / se;
    z2 += z * z;
  }
  EXPECT_LT(z2 / kSeeds, 2.05);
}

TEST(FaultDetector, RejectsInvalidOptions) {
  FaultDetectorOptions o;
  o.persistence = 0;
  EXPECT_THROW(FaultDetector(missionVehicle(test::bundledScenario("paper-10wp")), 0.2, o),
               std::invalid_argument);
  EXPECT_THROW(FaultDetector(missionVehicle(test::bundledScenario("paper-10wp")), -1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace pdm

namespace pdm {
namespace {

// Every diagnosis DX raises over the truth's whole flight of the initial route of `sc`.
std::vector<FaultDiagnosis> allDiagnoses(const Scenario& sc, std::uint64_t seed) {
  const SensorSettings sensors = sc.sensors.value_or(SensorSettings{});
  TruthVehicle truth(sc, seed, sensors.rate_hz);
  const SensorModel sensor(sensors, seed);
  FaultDetector dx(missionVehicle(sc), sensors.current_sigma_a);
  std::vector<FaultDiagnosis> out;
  std::vector<TruthSample> samples;
  std::vector<TruthEvent> events;
  for (long k = 0; !truth.ended(); ++k) {
    samples.clear();
    truth.advanceTo(static_cast<double>(k) / sensors.rate_hz, samples, events);
    for (const TruthSample& s : samples)
      if (auto d = dx.update(sensor.measure(s))) out.push_back(*d);
  }
  return out;
}

}  // namespace

// The second stage: after the paper's fault, a second fault of the same motor at 0.3 (a third more pack
// current) is diagnosed as such, and without it the stage stays silent for the rest of the flight.
TEST(FaultDetector, ASecondFaultOfTheFailedMotorIsDiagnosedAndOnlyThen) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Scenario sc = test::bundledScenario("paper-10wp-uncertain");
    const std::vector<FaultDiagnosis> single = allDiagnoses(sc, seed);
    ASSERT_EQ(single.size(), 1u) << "seed " << seed << ": no further alarm without a further fault";
    MotorFault second;
    second.motor = 2;
    second.efficiency = 0.3;
    second.onset.kind = FaultOnset::Kind::Time;
    second.onset.time_s = single.front().t_s + 60.0;
    sc.faults.push_back(second);
    const std::vector<FaultDiagnosis> both = allDiagnoses(sc, seed);
    ASSERT_GE(both.size(), 2u) << "seed " << seed;
    EXPECT_EQ(both[1].motor, 2);
    EXPECT_GE(both[1].t_s, second.onset.time_s);
    EXPECT_LE(both[1].t_s - second.onset.time_s, 10.0);
    EXPECT_NEAR(both[1].onset_estimate_s, second.onset.time_s, 2.0) << "the change point";
    // As for the first diagnosis, noise moves the estimate by a few thousandths; 0.01 catches a bias.
    EXPECT_NEAR(both[1].efficiency_estimate, 0.3, 0.01) << "seed " << seed;
  }
}

}  // namespace pdm
