// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/planner_params.h"

#include <gtest/gtest.h>

namespace pdm {
namespace {

PlannerParams sample() {
  return PlannerParams({{"particles", ParamSpec::Type::Int, 1, 1000, "10", {}, "K"},
                        {"theta", ParamSpec::Type::Double, 0, 1, "0.5", {}, ""},
                        {"memo", ParamSpec::Type::Bool, 0, 0, "true", {}, ""},
                        {"resample", ParamSpec::Type::Choice, 0, 0, "systematic", {"systematic", "multinomial"}, ""}});
}

}  // namespace

TEST(PlannerParams, DefaultsUntilSet) {
  PlannerParams p = sample();
  EXPECT_EQ(p.getInt("particles"), 10);
  EXPECT_DOUBLE_EQ(p.getDouble("theta"), 0.5);
  EXPECT_TRUE(p.getBool("memo"));
  EXPECT_EQ(p.getChoice("resample"), "systematic");
  EXPECT_NO_THROW(p.set("particles", "30"));
  EXPECT_EQ(p.getInt("particles"), 30);
  EXPECT_TRUE(p.isSet("particles"));
}

TEST(PlannerParams, RejectsBadValuesWithTheParameterNamed) {
  PlannerParams p = sample();
  for (const auto& [name, value] : std::vector<std::pair<std::string, std::string>>{
           {"particles", "0"}, {"particles", "2.5"}, {"particles", "ten"}, {"particles", "1e9"}, {"theta", "nan"},
           {"theta", "1.5"}, {"memo", "yes"}, {"resample", "stratified"}}) {
    try {
      p.set(name, value);
      ADD_FAILURE() << name << "=" << value << " was accepted";
    } catch (const ConfigurationError& e) {
      EXPECT_EQ(e.where(), name);
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  try {
    p.set("depth", "3");
    ADD_FAILURE() << "depth was accepted";
  } catch (const std::invalid_argument& e) {                                // a ConfigurationError is one
    EXPECT_NE(std::string(e.what()).find("particles"), std::string::npos);  // lists what the planner takes
  }
  EXPECT_EQ(p.getInt("particles"), 10);                        // nothing changed
}

}  // namespace pdm
