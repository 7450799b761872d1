// SPDX-License-Identifier: GPL-3.0-or-later
// `pdm fly` and `pdm campaign` end to end (docs/formats.md#flights-and-campaigns): the JSON keys, the log's
// reproducibility, exit codes, bad `sensors` / `dm` values and bad `--shard`, and the byte-for-byte merge of
// shards.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_temp_dir.h"
#include "run_pdm.h"

namespace pdm {
namespace {

using test::CliTempDir;
using test::readWholeFile;
using test::runPdm;

const std::string kFlyUncertain = std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp-uncertain.json";
// Few samples keep each flight well under a second or two; the loop's logic is the same.
const std::string kSmall = " --param samples=10 --param band_samples=100 ";

// The uncertain preset with `edit` applied, written into `dir` as NAME.
std::string editedScenario(const CliTempDir& dir, const std::string& name,
                           const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(readWholeFile(kFlyUncertain));
  edit(j);
  std::ofstream(dir / name) << j.dump(2);
  return dir.quoted(name);
}

TEST(FlyCli, JsonHasTheContractKeysAndTheLogRepeats) {
  const CliTempDir dir("fly_json");
  const auto r = runPdm("fly \"" + kFlyUncertain + "\" --seed 3 --json --log " + dir.quoted("a.jsonl") + kSmall);
  ASSERT_LE(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"outcome", "reward", "reward_collected", "visited", "duration_s", "seed", "faults",
                          "detections", "detection_delay_s", "false_alarms", "replans"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(r.exit_code, j["outcome"] == "home" ? 0 : 1);
  ASSERT_FALSE(j["replans"].empty());
  EXPECT_EQ(j["replans"][0]["reason"], "fault_detected");
  EXPECT_TRUE(j["replans"][0].contains("planner_wall_s"));
  const auto again = runPdm("fly \"" + kFlyUncertain + "\" --seed 3 --threads 1 --log " + dir.quoted("b.jsonl") +
                            " --csv " + dir.quoted("t.csv") + kSmall);
  EXPECT_EQ(again.exit_code, r.exit_code) << again.err;
  const std::string log = readWholeFile(dir / "a.jsonl");
  EXPECT_FALSE(log.empty());
  EXPECT_EQ(log, readWholeFile(dir / "b.jsonl")) << "the same seed gives the same log, byte for byte";
  EXPECT_EQ(log.find("wall"), std::string::npos);
  const std::string csv = readWholeFile(dir / "t.csv");
  EXPECT_EQ(csv.rfind("t_s,x_m,y_m,z_m,airspeed_mps,voltage_v,current_a,", 0), 0u);
}

TEST(FlyCli, BadSensorsAndDmValuesExitTwoNamingTheProblem) {
  const CliTempDir dir("fly_bad");
  struct Case {
    const char* pointer;
    std::function<void(nlohmann::json&)> edit;
  };
  const std::vector<Case> cases = {
      {"/sensors/rate_hz",
       [](nlohmann::json& j) {
         j["sensors"] = {{"rate_hz", 0}};
       }},
      {"/sensors/rate_hz",
       [](nlohmann::json& j) {
         j["sensors"] = {{"rate_hz", 101}};
       }},
      {"/sensors/voltage_sigma_v",
       [](nlohmann::json& j) {
         j["sensors"] = {{"voltage_sigma_v", -0.1}};
       }},
      {"/dm/latency_s",
       [](nlohmann::json& j) {
         j["dm"] = {{"latency_s", -1}};
       }},
      {"/dm/deviation_band",
       [](nlohmann::json& j) {
         j["dm"] = {{"deviation_band", {0.9, 0.1}}};
       }},
      {"/dm/deviation_samples",
       [](nlohmann::json& j) {
         j["dm"] = {{"deviation_samples", 0}};
       }},
      {"/dm/min_replan_interval_s",
       [](nlohmann::json& j) {
         j["dm"] = {{"min_replan_interval_s", -5}};
       }},
  };
  int n = 0;
  for (const Case& c : cases) {
    const std::string path = editedScenario(dir, "bad" + std::to_string(n++) + ".json", c.edit);
    const auto fly = runPdm("fly " + path + " --json");
    EXPECT_EQ(fly.exit_code, 2) << c.pointer;
    EXPECT_NE(fly.err.find(c.pointer), std::string::npos) << c.pointer << ": " << fly.err;
    const auto campaign = runPdm("campaign " + path + " --runs 2 --out " + dir.quoted("o"));
    EXPECT_EQ(campaign.exit_code, 2) << c.pointer;
    EXPECT_NE(campaign.err.find(c.pointer), std::string::npos) << c.pointer << ": " << campaign.err;
  }
}

// Each `replan` event of a JSON Lines log.
std::vector<nlohmann::json> replanEvents(const std::string& log) {
  std::vector<nlohmann::json> out;
  std::size_t begin = 0;
  while (begin < log.size()) {
    const std::size_t end = log.find('\n', begin);
    const auto e = nlohmann::json::parse(log.substr(begin, end - begin));
    if (e["type"] == "replan") out.push_back(e);
    begin = end == std::string::npos ? log.size() : end + 1;
  }
  return out;
}

TEST(FlyCli, RiskAwareFalsePlansOnTheMeanAlone) {
  const CliTempDir dir("fly_deterministic");
  const std::string common = "fly \"" + kFlyUncertain + "\" --seed 3 --threads 1" + kSmall;
  const auto aware = runPdm(common + "--log " + dir.quoted("aware.jsonl"));
  ASSERT_LE(aware.exit_code, 1) << aware.err;
  const auto mean = runPdm(common + "--param risk_aware=false --log " + dir.quoted("mean.jsonl"));
  ASSERT_LE(mean.exit_code, 1) << mean.err;
  const auto a = replanEvents(readWholeFile(dir / "aware.jsonl"));
  const auto m = replanEvents(readWholeFile(dir / "mean.jsonl"));
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(a[0]["samples"], 10);  // the chance constraint on the 10 planning samples
  for (const auto& e : m) {
    EXPECT_EQ(e["samples"], 1) << e.dump();  // the belief's mean, no failure allowed
    EXPECT_EQ(e["allowed"], 0) << e.dump();
  }
  const auto bad = runPdm(common + "--param risk_aware=no --json");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--param risk_aware"), std::string::npos) << bad.err;
}

TEST(CampaignCli, BadShardExitsTwo) {
  const CliTempDir dir("campaign_shard");
  for (const char* shard : {"3/3", "0/0", "1", "a/3", "-1/3", "1/3/4", "2/1"}) {
    const auto r =
        runPdm("campaign \"" + kFlyUncertain + "\" --runs 3 --shard " + shard + " --out " + dir.quoted("o"));
    EXPECT_EQ(r.exit_code, 2) << shard;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << shard << ": " << r.err;
  }
}

TEST(CampaignCli, MergeOfThreeShardsEqualsTheUnshardedRunByteForByte) {
  const CliTempDir dir("campaign_merge");
  const std::string common = "campaign \"" + kFlyUncertain + "\" --runs 5 --seed 11" + kSmall;
  const auto whole = runPdm(common + "--threads 2 --out " + dir.quoted("whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  for (int i = 0; i < 3; ++i) {
    const auto shard = runPdm(common + "--threads 1 --shard " + std::to_string(i) + "/3 --out " +
                              dir.quoted("s" + std::to_string(i)));
    ASSERT_EQ(shard.exit_code, 0) << shard.err;
  }
  const auto merge = runPdm("campaign merge " + dir.quoted("s2") + " " + dir.quoted("s0") + " " +
                            dir.quoted("s1") + " --out " + dir.quoted("merged"));
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  const std::string runs = readWholeFile(dir / "whole" / "runs.csv");
  EXPECT_EQ(runs.rfind("seed,outcome,reward,duration_s,detection_delay_s,replans,false_alarms\n", 0), 0u);
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 6);
  EXPECT_EQ(runs, readWholeFile(dir / "merged" / "runs.csv"));
  EXPECT_EQ(readWholeFile(dir / "whole" / "summary.json"), readWholeFile(dir / "merged" / "summary.json"));
  // Shard 1 of 3 flew k = 1 and 4: truth seeds 12 and 15.
  const std::string s1 = readWholeFile(dir / "s1" / "runs.csv");
  EXPECT_NE(s1.find("\n12,"), std::string::npos);
  EXPECT_NE(s1.find("\n15,"), std::string::npos);
  EXPECT_EQ(std::count(s1.begin(), s1.end(), '\n'), 3);
  const auto summary = nlohmann::json::parse(readWholeFile(dir / "whole" / "summary.json"));
  EXPECT_EQ(summary["runs"], 5);
  for (const char* key : {"home", "p_home", "p_home_lower", "reward", "detection_delay_s",
                          "replans_per_flight", "false_alarms"})
    EXPECT_TRUE(summary.contains(key)) << key;
  // Merging a shard twice is an error, not a double count.
  const auto twice =
      runPdm("campaign merge " + dir.quoted("s0") + " " + dir.quoted("s0") + " --out " + dir.quoted("bad"));
  EXPECT_EQ(twice.exit_code, 2);
}

}  // namespace
}  // namespace pdm
