// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/json_pretty_writer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pdm {
namespace {

using J = nlohmann::ordered_json;

TEST(JsonPrettyWriter, KeepsKeyOrderAndIndentsByTwoSpaces) {
  J j = J::object();
  j["zeta"] = 1;
  j["alpha"] = J::array({J::object({{"k", std::string(120, 'x')}}), J::array({J::array({1, 2})})});
  // Too long for one line, and holding containers: broken; each scalar-only object stays on one line.
  EXPECT_EQ(prettyJson(j), "{\n  \"zeta\": 1,\n  \"alpha\": [\n    {\"k\": \"" + std::string(120, 'x') +
                               "\"},\n    [[1, 2]]\n  ]\n}\n");
}

TEST(JsonPrettyWriter, ShortContainersStayOnOneLine) {
  J j = J::object();
  j["home"] = {{"lat_deg", 37.086}, {"lon_deg", -76.381}};
  j["sim"] = {{"tol", {{"x", 50}}}, {"list", J::array()}, {"empty", J::object()}};
  EXPECT_EQ(prettyJson(j),
            "{\n  \"home\": {\"lat_deg\": 37.086, \"lon_deg\": -76.381},\n"
            "  \"sim\": {\"tol\": {\"x\": 50}, \"list\": [], \"empty\": {}}\n}\n");
}

TEST(JsonPrettyWriter, LongScalarArraysStayOnOneLine) {
  J j = J::object();
  j["route"] = J::array();
  for (int i = 0; i < 100; ++i) j["route"].push_back(i);
  const auto text = prettyJson(j);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
}

TEST(JsonPrettyWriter, OutputParsesBackToTheSameValue) {
  const J j = J::parse(R"({"b": [1, {"c": [true, null, "s\"q"]}], "a": -0.125, "u": "\u00e9"})");
  EXPECT_EQ(J::parse(prettyJson(j)), j);
}

TEST(JsonPrettyWriter, InvalidUtf8IsReplacedNotThrown) {
  J j = J::object();
  j["name"] = std::string("bad \xff byte");
  std::string text;
  EXPECT_NO_THROW(text = prettyJson(j));
  J parsed;
  EXPECT_NO_THROW(parsed = J::parse(text));
  EXPECT_TRUE(parsed.contains("name"));
}

TEST(JsonNumber, IntegralValuesAreWrittenAsIntegers) {
  EXPECT_EQ(jsonNumber(500.0).dump(), "500");
  EXPECT_EQ(jsonNumber(-2300.0).dump(), "-2300");
  EXPECT_TRUE(jsonNumber(500.0).is_number_integer());
  EXPECT_EQ(jsonNumber(0.1).dump(), "0.1");
  EXPECT_EQ(jsonNumber(1.50528e-17).dump(), "1.50528e-17");
  EXPECT_EQ(jsonNumber(1e20).dump(), "1e+20");
  EXPECT_TRUE(jsonNumber(-0.0).is_number_float());
  EXPECT_TRUE(std::signbit(jsonNumber(-0.0).get<double>()));
}

TEST(JsonNumber, ShortestFormRoundTripsExactly) {
  for (double v : {0.1 + 0.2, 1.0 / 3.0, 123456.789012345678, 6.02214076e23, -4.9e-324}) {
    const double back = J::parse(jsonNumber(v).dump()).get<double>();
    EXPECT_EQ(back, v);
  }
}

}  // namespace
}  // namespace pdm
