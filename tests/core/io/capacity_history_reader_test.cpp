// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/capacity_history_reader.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace pdm {
namespace {

void expectHistoryError(const std::string& text, const std::vector<std::string>& parts) {
  const CapacityHistoryRead r = parseCapacityHistoryCsv(text, "history.csv");
  EXPECT_FALSE(r.history.has_value()) << text;
  for (const auto& p : parts)
    EXPECT_NE(r.error.find(p), std::string::npos) << "\"" << p << "\" not in: " << r.error;
}

TEST(CapacityHistoryReader, ReadsTheNasaHistoryAsItIs) {
  const CapacityHistoryRead r =
      readCapacityHistoryCsv(std::filesystem::path(PDM_TEST_DATA_DIR) / "battery" / "b0005_capacity.csv");
  ASSERT_TRUE(r.history) << r.error;
  ASSERT_EQ(r.history->size(), 168u);
  EXPECT_EQ(r.history->cycle.front(), 1);
  EXPECT_EQ(r.history->cycle.back(), 168);
  EXPECT_NEAR(r.history->capacity_ah.front(), 1.8564874208181574, 1e-15);
}

TEST(CapacityHistoryReader, AcceptsTheOtherNamesAndIgnoresExtraColumns) {
  const CapacityHistoryRead r =
      parseCapacityHistoryCsv("note,Capacity_Ah,CYCLE\nx,2.0,3\ny,1.9,5\n", "h.csv");
  ASSERT_TRUE(r.history) << r.error;
  EXPECT_EQ(r.history->cycle, (std::vector<int>{3, 5}));
  EXPECT_EQ(r.history->capacity_ah, (std::vector<double>{2.0, 1.9}));
}

TEST(CapacityHistoryReader, BadRowsNameTheRowAndColumn) {
  expectHistoryError("cycle,capacity\n1,2\n1,1.9\n",
              {"history.csv", "row 2 (line 3)", "\"cycle\"", "must increase"});
  expectHistoryError("cycle,capacity\n1,2\n2.5,1.9\n", {"row 2", "whole number"});
  expectHistoryError("cycle,capacity\n1,2\n2,0\n", {"row 2", "\"capacity\"", "> 0"});
  expectHistoryError("cycle,capacity\n1,2\n2,abc\n", {"row 2", "not a number"});
  expectHistoryError("cycle,ah\n1,2\n2,1.9\n", {"no capacity column"});
  expectHistoryError("n,capacity\n1,2\n2,1.9\n", {"no cycle column"});
  expectHistoryError("cycle,capacity\n1,2\n", {"too few rows"});
}

}  // namespace
}  // namespace pdm
