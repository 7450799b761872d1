// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of prediction under uncertainty (docs/formats.md#prediction-under-uncertainty-the-command-line): `pdm predict --json` keys and exit
// codes, `--routes` on the same samples, the CRN property between `plan --risk` and `predict`, results that
// do not depend on the thread count, the point of no return at the risk level, `battery --samples`, and
// bad input. The sample counts are small: every assertion is exact (same samples), none statistical.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_temp_dir.h"
#include "run_pdm.h"

namespace pdm::test {
namespace {

const std::string kPredictUncertain = "\"" + std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp-uncertain.json\"";

nlohmann::json parse(const PdmRun& r) { return nlohmann::json::parse(r.out); }

TEST(PredictCli, JsonHasTheContractsKeysAndTheExitCodeFollowsTheRisk) {
  const PdmRun r = runPdm("predict " + kPredictUncertain + " --route 7,8,4,9,1 --samples 40 --json");
  const auto j = parse(r);
  for (const char* key : {"method", "samples", "seed", "risk", "failures", "allowed", "p_failure", "p_failure_upper",
                          "failure_reasons", "reward", "reward_collected", "soc_end", "max_motor_temp_c", "duration_s",
                          "energy_index_end", "health_index_end", "margin", "failure_time_s", "wall_s", "threads"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"mean", "p5", "p50", "p95"}) EXPECT_TRUE(j["soc_end"].contains(key)) << key;
  EXPECT_EQ(j["samples"], 40);
  EXPECT_EQ(j["allowed"], 2);  // floor(0.05 * 40)
  // 7,8,4,9,1 runs the surviving motor at its 70 C limit: many samples overheat, over the risk: exit 1.
  EXPECT_GT(j["failures"].get<int>(), 2);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_GT(j["failure_reasons"]["motor_temperature"].get<int>(), 0);
}

TEST(PredictCli, RoutesFileGivesOneLinePerRouteOnTheSameSamples) {
  CliTempDir dir("predict_routes");
  std::ofstream(dir / "routes.txt") << "4,8,9,7,1\n\n7,8,4,9,1\n";
  const PdmRun lines = runPdm("predict " + kPredictUncertain + " --routes " + dir.quoted("routes.txt") + " --samples 30");
  ASSERT_EQ(lines.exit_code, 0) << lines.err;
  std::istringstream in(lines.out);
  std::string first, second, extra;
  ASSERT_TRUE(std::getline(in, first));
  ASSERT_TRUE(std::getline(in, second));
  EXPECT_FALSE(std::getline(in, extra));
  const auto a = nlohmann::json::parse(first), b = nlohmann::json::parse(second);
  EXPECT_EQ(a["route"], nlohmann::json({4, 8, 9, 7, 1}));
  EXPECT_EQ(b["route"], nlohmann::json({7, 8, 4, 9, 1}));
  const auto alone = parse(runPdm("predict " + kPredictUncertain + " --route 7,8,4,9,1 --samples 30 --json"));
  EXPECT_EQ(b["failures"], alone["failures"]);
  EXPECT_EQ(b["max_motor_temp_c"], alone["max_motor_temp_c"]);
}

TEST(PredictCli, ThePlannersFailureCountIsPredictsOnTheSameSamples) {
  const PdmRun plan = runPdm("plan " + kPredictUncertain + " --planner beam --samples 40 --eval-samples 60 --json");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const auto p = parse(plan);
  EXPECT_EQ(p["samples"], 40);
  ASSERT_TRUE(p["eval"].is_object());
  EXPECT_EQ(p["eval"]["samples"], 60);
  std::string route;
  for (const auto& id : p["route"]) route += (route.empty() ? "" : ",") + std::to_string(id.get<int>());
  const auto predicted = parse(runPdm("predict " + kPredictUncertain + " --route " + route + " --samples 40 --json"));
  EXPECT_EQ(p["failures"], predicted["failures"]);
}

TEST(PredictCli, ResultsDoNotDependOnTheThreadCount) {
  auto one = parse(runPdm("predict " + kPredictUncertain + " --route 4,8,9,7,1 --samples 30 --threads 1 --json"));
  auto two = parse(runPdm("predict " + kPredictUncertain + " --route 4,8,9,7,1 --samples 30 --threads 2 --json"));
  for (auto* j : {&one, &two}) {
    j->erase("wall_s");
    j->erase("threads");
  }
  EXPECT_EQ(one, two);
}

TEST(PredictCli, PointOfNoReturnAtTheRiskLevel) {
  const PdmRun r = runPdm("predict " + kPredictUncertain + " --route 3,7,9,10,1 --samples 20 --no-return --json");
  const auto j = parse(r);
  ASSERT_TRUE(j.contains("point_of_no_return"));
  ASSERT_TRUE(j["point_of_no_return"].is_object());
  const double t = j["point_of_no_return"]["t_s"].get<double>();
  // Before this route's deterministic failure in calm air (461 s), and after the fault (128 s).
  EXPECT_GT(t, 128.0);
  EXPECT_LT(t, 461.3);
  EXPECT_EQ(runPdm("predict " + kPredictUncertain + " --route 3,7,9,10,1 --method ut --no-return").exit_code, 2);
}

TEST(PredictCli, BatterySamplesGiveEodQuantiles) {
  const PdmRun r = runPdm("battery --current 5 --initial-soc 0.8 --samples 20 --soc-sigma 0.02 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = parse(r);
  for (const char* key : {"mean", "p5", "p25", "p50", "p75", "p95"}) EXPECT_TRUE(j["eod_s"].contains(key)) << key;
  EXPECT_LE(j["eod_s"]["p5"].get<double>(), j["eod_s"]["p95"].get<double>());
}

TEST(PredictCli, BadInputExitsWith2NamingTheOption) {
  const PdmRun risk = runPdm("predict " + kPredictUncertain + " --route 4,8,9,7,1 --risk 1.5");
  EXPECT_EQ(risk.exit_code, 2);
  EXPECT_NE(risk.err.find("--risk"), std::string::npos) << risk.err;
  const PdmRun method = runPdm("predict " + kPredictUncertain + " --method foo");
  EXPECT_EQ(method.exit_code, 2);
  EXPECT_NE(method.err.find("--method"), std::string::npos) << method.err;
  const PdmRun samples = runPdm("predict " + kPredictUncertain + " --samples 0");
  EXPECT_EQ(samples.exit_code, 2);
  EXPECT_NE(samples.err.find("--samples"), std::string::npos) << samples.err;
  const PdmRun route = runPdm("predict " + kPredictUncertain + " --route 4,99,1");
  EXPECT_EQ(route.exit_code, 2);
  const PdmRun plan = runPdm("plan " + kPredictUncertain + " --planner beam --risk 0");
  EXPECT_EQ(plan.exit_code, 2);
  EXPECT_NE(plan.err.find("--risk"), std::string::npos) << plan.err;
}

}  // namespace
}  // namespace pdm::test
