// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/battery_param_names.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

namespace pdm {
namespace {

TEST(BatteryParamNames, CoverEveryMemberOnceByItsDocumentedName) {
  const auto names = batteryParamNames();
  // BatteryParams is a flat struct of doubles: the table must name each one.
  EXPECT_EQ(names.size(), sizeof(BatteryParams) / sizeof(double));
  std::set<std::string> seen_names;
  for (const auto& entry : names) {
    EXPECT_TRUE(seen_names.insert(std::string(entry.name)).second) << entry.name;
  }
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = i + 1; j < names.size(); ++j)
      EXPECT_NE(names[i].member, names[j].member) << names[i].name << " and " << names[j].name;
  for (const char* name : {"qMax", "CMax", "Rs", "Cs",   "Rcp0",     "Rcp1", "Rcp2", "Ccp", "Cbp0", "Cbp1",
                           "Cbp2", "Cbp3", "Rp", "VEOD", "VDropoff", "Ta",   "Jt",   "ha",  "hcp",  "hcs"})
    EXPECT_NE(findBatteryParam(name), nullptr) << name;
}

TEST(BatteryParamNames, LookUpReachesTheMember) {
  BatteryParams p;
  const BatteryParamName* rs = findBatteryParam("Rs");
  ASSERT_NE(rs, nullptr);
  p.*rs->member = 0.01;
  EXPECT_EQ(p.Rs, 0.01);
  EXPECT_EQ(findBatteryParam("rs"), nullptr);  // case-sensitive
  EXPECT_EQ(findBatteryParam("capacity"), nullptr);
}

TEST(BatteryParamNames, DefaultCellAndPacksPassTheChecks) {
  EXPECT_EQ(checkBatteryParams(BatteryParams::defaultCell()), "");
  EXPECT_EQ(checkBatteryParams(BatteryParams::defaultCell().pack(10, 5.5)), "");
}

TEST(BatteryParamNames, RejectNonFiniteAndOutOfRangeValuesByName) {
  const auto& rs = *findBatteryParam("Rs");
  EXPECT_EQ(checkBatteryParam(rs, 0.0), "Rs must be > 0");
  EXPECT_EQ(checkBatteryParam(rs, -1.0), "Rs must be > 0");
  EXPECT_EQ(checkBatteryParam(rs, std::nan("")), "Rs must be a finite number");
  EXPECT_EQ(checkBatteryParam(rs, std::numeric_limits<double>::infinity()), "Rs must be a finite number");
  EXPECT_EQ(checkBatteryParam(*findBatteryParam("hcp"), 0.0), "");
  EXPECT_EQ(checkBatteryParam(*findBatteryParam("hcp"), -0.1), "hcp must be >= 0");
  EXPECT_EQ(checkBatteryParam(*findBatteryParam("Cbp0"), -1e3), "");  // polynomial terms take any sign

  BatteryParams p;
  p.Cs = -2.0;
  EXPECT_EQ(checkBatteryParams(p), "Cs must be > 0");
}

TEST(BatteryParamNames, RejectABulkCapacitanceThatVanishesInsideTheSocRange) {
  BatteryParams p;
  p.Cbp3 = -100.0;  // C_b(0) = Cbp3 < 0
  EXPECT_NE(checkBatteryParams(p).find("bulk capacitance"), std::string::npos);
}

}  // namespace
}  // namespace pdm
