// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/battery_cell_file.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/battery_param_names.h"

namespace pdm {
namespace {

TEST(BatteryCellFile, NamesOverlayTheDefaultCell) {
  const BatteryCellLoad r =
      parseBatteryCellText(R"({"qMax": 7000, "Rs": 0.02, "initial_soc": 0.97})", "c.json");
  ASSERT_TRUE(r.cell) << r.error;
  BatteryParams expected = BatteryParams::defaultCell();
  expected.qMax = 7000;
  expected.Rs = 0.02;
  EXPECT_EQ(r.cell->params, expected);
  EXPECT_EQ(r.cell->initial_soc, 0.97);
  EXPECT_EQ(parseBatteryCellText("{}", "c.json").cell->initial_soc, 1.0);
}

TEST(BatteryCellFile, WritesEveryNameAndReadsBackEqual) {
  BatteryCellFile c;
  c.params.qMax = 6794.5504477795575;
  c.params.Cbp0 = -198.55768550123366;
  c.params.Rcp1 = 9.891334376266603e-11;
  c.initial_soc = 0.9871;
  const std::string text = writeBatteryCellText(c);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j.size(), batteryParamNames().size() + 1);
  const BatteryCellLoad back = parseBatteryCellText(text, "c.json");
  ASSERT_TRUE(back.cell) << back.error;
  EXPECT_EQ(*back.cell, c);
}

TEST(BatteryCellFile, BadKeysAndValuesAreNamed) {
  auto error = [](const std::string& text) { return parseBatteryCellText(text, "c.json").error; };
  EXPECT_NE(error(R"({"capacity_mah": 2000})").find("unknown battery parameter \"capacity_mah\""),
            std::string::npos);
  EXPECT_NE(error(R"({"Rs": -1})").find("Rs must be > 0"), std::string::npos);
  EXPECT_NE(error(R"({"Rs": "low"})").find("Rs must be a number"), std::string::npos);
  EXPECT_NE(error(R"({"initial_soc": 1.2})").find("initial_soc must be in (0, 1]"), std::string::npos);
  EXPECT_NE(error(R"({"initial_soc": 0})").find("initial_soc"), std::string::npos);
  EXPECT_NE(error("[1, 2]").find("expected a JSON object"), std::string::npos);
  EXPECT_NE(error("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(error(R"({"Cbp2": -5000})").find("bulk capacitance"), std::string::npos);
  EXPECT_EQ(error(R"({"Rs": -1})").rfind("c.json: ", 0), 0u);
}

}  // namespace
}  // namespace pdm
