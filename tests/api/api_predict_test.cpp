// SPDX-License-Identifier: GPL-3.0-or-later
// pdm::api::predict, battery and fly against their command-line twins (`predict --json`, `battery --json`,
// `fly --json`), and their tables against the CSV columns.
#include <gtest/gtest.h>

#include "api_test_support.h"

namespace pdm::api {
namespace {

using test::pdmJson;
using test::scenarioPath;
using test::withoutWallTime;

TEST(ApiPredict, MonteCarloGivesTheJsonOfPdmPredict) {
  PredictRequest request;
  request.scenario = test::scenario("paper-10wp-uncertain.json");
  request.route = {4, 8, 9, 7, 1};
  request.samples = 30;
  request.threads = 2;
  request.curves = true;
  const Prediction p = predict(request);
  // With curves the samples are recorded (the integrator then also stops at each output time): --csv.
  const std::string csv = std::string(::testing::TempDir()) + "pdm_api_predict.csv";
  EXPECT_EQ(withoutWallTime(nlohmann::json::parse(toJson(p))),
            withoutWallTime(pdmJson("predict " + scenarioPath("paper-10wp-uncertain.json") +
                                    " --route 4,8,9,7,1 --samples 30 --threads 2 --json --csv " + csv)));
  std::FILE* f = std::fopen(csv.c_str(), "r");
  ASSERT_NE(f, nullptr);
  char header[4096] = {};
  ASSERT_NE(std::fgets(header, sizeof header, f), nullptr);
  std::fclose(f);
  std::string names;
  for (const std::string& n : p.curves.names) names += (names.empty() ? "" : ",") + n;
  EXPECT_EQ(names + "\n", header);
  ASSERT_FALSE(p.curves.names.empty());
  EXPECT_EQ(p.curves.names.front(), "t_s");
  EXPECT_EQ(p.curves.names[1], "soc_p5");
  EXPECT_EQ(p.curves.names.back(), "alive_fraction");
  EXPECT_EQ(p.curves.column("soc_p50").size(), p.curves.rows());
}

TEST(ApiPredict, TheUnscentedTransformAndItsRules) {
  PredictRequest request;
  request.scenario = test::scenario("paper-10wp-uncertain.json");
  request.method = "ut";
  const Prediction p = predict(request);
  EXPECT_EQ(p.method, "ut");
  EXPECT_FALSE(p.p_failure.has_value());
  EXPECT_EQ(withoutWallTime(nlohmann::json::parse(toJson(p))),
            withoutWallTime(
                pdmJson("predict " + scenarioPath("paper-10wp-uncertain.json") + " --method ut --json")));
  request.no_return = true;
  EXPECT_THROW((void)predict(request), ConfigurationError);
  request.method = "xx";
  EXPECT_THROW((void)predict(request), ConfigurationError);
}

TEST(ApiPredict, ACancelledPredictionThrowsCancelled) {
  PredictRequest request;
  request.scenario = test::scenario("paper-10wp-uncertain.json");
  request.samples = 50;
  std::stop_source source;
  source.request_stop();
  request.stop = source.get_token();
  EXPECT_THROW((void)predict(request), Cancelled);
}

TEST(ApiBattery, OneDischargeGivesTheJsonAndCurveOfPdmBattery) {
  BatteryRequest request;
  request.current_a = 4.0;
  request.dt_s = 10.0;
  request.params = {{"Rs", 0.02}};
  const BatteryReport b = battery(request);
  ASSERT_TRUE(b.reached_eod);
  ASSERT_TRUE(b.eod_s.has_value());
  const std::string params = std::string(::testing::TempDir()) + "pdm_api_battery.json";
  std::FILE* f = std::fopen(params.c_str(), "w");
  std::fputs("{\"Rs\": 0.02}", f);
  std::fclose(f);
  EXPECT_EQ(nlohmann::json::parse(toJson(b)),
            pdmJson("battery --current 4 --dt 10 --params " + params + " --json"));
  EXPECT_EQ(b.curve.names, (std::vector<std::string>{"t_s", "voltage_v", "soc"}));
  EXPECT_EQ(b.curve.column("t_s").back(), *b.eod_s);  // the last row is at end of discharge
}

TEST(ApiBattery, SampledDischargesAndBadParameters) {
  BatteryRequest request;
  request.current_a = 4.0;
  request.dt_s = 10.0;
  request.samples = 20;
  request.soc_sigma = 0.05;
  request.initial_soc = 0.9;
  const BatteryReport b = battery(request);
  EXPECT_EQ(nlohmann::json::parse(toJson(b)),
            pdmJson("battery --current 4 --dt 10 --samples 20 --soc-sigma 0.05 --initial-soc 0.9 --json"));
  request.params = {{"qMax", -1.0}};
  try {
    (void)battery(request);
    FAIL();
  } catch (const ConfigurationError& e) {
    EXPECT_EQ(e.where(), "qMax");
  }
  request.params = {{"nosuch", 1.0}};
  EXPECT_THROW((void)battery(request), ConfigurationError);
  request.params.clear();
  request.soc_sigma.reset();
  EXPECT_THROW((void)battery(request), ConfigurationError);  // samples without soc_sigma
}

TEST(ApiFly, ARehearsedFlightGivesTheJsonOfPdmFly) {
  FlyRequest request;
  request.scenario = test::scenario("paper-10wp-uncertain.json");
  request.params = {{"samples", "10"}, {"band_samples", "50"}};
  request.threads = 2;
  const FlyReport r = fly(request);
  EXPECT_EQ(withoutWallTime(nlohmann::json::parse(toJson(r))),
            withoutWallTime(pdmJson("fly " + scenarioPath("paper-10wp-uncertain.json") +
                                    " --param samples=10 --param band_samples=50 --threads 2 --json")));
  EXPECT_FALSE(r.log.empty());
  ASSERT_GT(r.telemetry.rows(), 0u);
  EXPECT_EQ(r.telemetry.names.front(), "t_s");
  EXPECT_EQ(r.telemetry.names.back(), "motor2_temp_c");
}

// The deterministic planner of `bench loop` (DM on the belief's mean) through the API, as `fly --param
// risk_aware=false` flies it.
TEST(ApiFly, RiskAwareFalseFliesAsTheCommandLineDoes) {
  FlyRequest request;
  request.scenario = test::scenario("paper-10wp-uncertain.json");
  request.params = {{"samples", "10"}, {"band_samples", "50"}, {"risk_aware", "false"}};
  request.seed = 4;
  request.threads = 2;
  EXPECT_EQ(withoutWallTime(nlohmann::json::parse(toJson(fly(request)))),
            withoutWallTime(pdmJson("fly " + scenarioPath("paper-10wp-uncertain.json") +
                                    " --param samples=10 --param band_samples=50 --param risk_aware=false"
                                    " --seed 4 --threads 2 --json")));
  request.params = {{"risk_aware", "no"}};
  try {
    (void)fly(request);
    FAIL();
  } catch (const ConfigurationError& e) {
    EXPECT_EQ(e.where(), "risk_aware");
  }
}

TEST(ApiFly, UnknownParametersAreNamed) {
  FlyRequest request;
  request.scenario = test::scenario("paper-10wp-uncertain.json");
  request.params = {{"width", "0"}};  // beam's width: out of range
  try {
    (void)fly(request);
    FAIL();
  } catch (const ConfigurationError& e) {
    EXPECT_EQ(e.where(), "width");
  }
  request.params = {{"samples", "zero"}};
  EXPECT_THROW((void)fly(request), ConfigurationError);
}

}  // namespace
}  // namespace pdm::api
