// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/campaign_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "loop/campaign.h"

namespace pdm {
namespace {

std::vector<CampaignRun> someRuns() {
  return {{7, MissionOutcome::home(), 377.0, 857.8253946746544, 2.2764905213596194, 1, 0},
          {3, MissionOutcome::failed(FailureReason::EndOfDischarge), 0.0, 1229.33, std::nullopt, 0, 1},
          {5, MissionOutcome::home(), 412.5, 900.0, 0.1, 2, 0}};
}

TEST(CampaignRun, CsvIsSortedBySeedAndReadsBackExactly) {
  const std::string text = runsCsvText(someRuns());
  EXPECT_EQ(text,
            "seed,outcome,reward,duration_s,detection_delay_s,replans,false_alarms\n"
            "3,end_of_discharge,0,1229.33,,0,1\n"
            "5,home,412.5,900,0.1,2,0\n"
            "7,home,377,857.8253946746544,2.2764905213596194,1,0\n");
  std::vector<CampaignRun> sorted = someRuns();
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.seed < b.seed; });
  EXPECT_EQ(parseRunsCsv(text), sorted);
  EXPECT_EQ(runsCsvText(parseRunsCsv(text)), text);
}

TEST(CampaignRun, ARallyLandingReadsBackAsARally) {
  const std::vector<CampaignRun> runs = {{9, MissionOutcome::rally(), 0.0, 700.5, std::nullopt, 1, 0}};
  const std::string text = runsCsvText(runs);
  EXPECT_EQ(text, std::string(kRunsCsvHeader) + "\n9,rally,0,700.5,,1,0\n");
  EXPECT_EQ(parseRunsCsv(text), runs);
  const auto j = nlohmann::json::parse(campaignSummaryJson(text));
  EXPECT_EQ(j["home"], 0);
  EXPECT_EQ(j["rally"], 1);
}

TEST(CampaignRun, MalformedFilesNameTheLineAndField) {
  EXPECT_THROW((void)parseRunsCsv("seed,outcome\n"), std::invalid_argument);
  const std::string header = std::string(kRunsCsvHeader) + "\n";
  try {
    (void)parseRunsCsv(header + "3,home,x,1,,0,0\n");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 2: field reward"), std::string::npos) << e.what();
  }
  try {
    (void)parseRunsCsv(header + "3,landed,1,2,,0,0\n");
    FAIL() << "an outcome that is neither home, rally nor a failure reason";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 2: field outcome"), std::string::npos) << e.what();
  }
  // Each field removed in turn is an error, never a silently shifted line.
  const std::string line = "3,home,1,2,3,4,5";
  for (std::size_t cut = 0; cut < 7; ++cut) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= line.size(); ++i)
      if (i == line.size() || line[i] == ',') {
        fields.push_back(line.substr(start, i - start));
        start = i + 1;
      }
    fields.erase(fields.begin() + static_cast<long>(cut));
    std::string shorter;
    for (std::size_t i = 0; i < fields.size(); ++i) shorter += (i ? "," : "") + fields[i];
    EXPECT_THROW((void)parseRunsCsv(header + shorter + "\n"), std::invalid_argument) << shorter;
  }
}

TEST(CampaignSummary, IsAPureFunctionOfTheRuns) {
  const std::string text = runsCsvText(someRuns());
  const std::string summary = campaignSummaryJson(text);
  EXPECT_EQ(summary, campaignSummaryJson(runsCsvText(parseRunsCsv(text))));
  const auto j = nlohmann::json::parse(summary);
  EXPECT_EQ(j["runs"], 3);
  EXPECT_EQ(j["home"], 2);
  EXPECT_EQ(j["false_alarms"], 1);
  EXPECT_DOUBLE_EQ(j["replans_per_flight"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["p_home"].get<double>(), 2.0 / 3.0);
  // Clopper-Pearson one-sided 95 %: for 2 of 3 the 5 % quantile of Beta(2, 2), where 3p^2 - 2p^3 = 0.05.
  EXPECT_NEAR(j["p_home_lower"].get<double>(), 0.1353, 1e-3);
  EXPECT_DOUBLE_EQ(j["detection_delay_s"]["p50"].get<double>(), 0.1 + (2.2764905213596194 - 0.1) * 0.5);
  EXPECT_TRUE(
      nlohmann::json::parse(campaignSummaryJson(std::string(kRunsCsvHeader) + "\n"))["reward"].is_null());
}

}  // namespace
}  // namespace pdm
