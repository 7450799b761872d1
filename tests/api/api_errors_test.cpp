// SPDX-License-Identifier: GPL-3.0-or-later
// The error hierarchy as a user catches it: one base (pdm::Error) and one standard exception per kind, each
// naming where the problem is.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "api_test_support.h"

namespace pdm::api {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("pdm_api_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(ApiErrors, ABadScenarioNamesEveryProblemsJsonPath) {
  std::string text = test::scenario("paper-07wp.json").toJson();
  const auto at = text.find("\"airspeed_mps\": ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("\"airspeed_mps\": ").size(), "\"airspeed_mps\": -5, \"x_airspeed\": ");
  const fs::path path = scratch("bad.json");
  std::ofstream(path) << text;
  try {
    (void)loadScenario(path.string());
    FAIL() << "loaded";
  } catch (const InputError& e) {
    ASSERT_FALSE(e.issues().empty());
    EXPECT_EQ(e.where(), e.issues().front().path);
    EXPECT_EQ(e.where().rfind("/waypoints/", 0), 0u) << e.where();
    EXPECT_NE(std::string(e.what()).find(path.string() + ": " + e.where() + ": "), std::string::npos)
        << e.what();
    EXPECT_EQ(e.source(), path.string());
  }
  EXPECT_THROW((void)loadScenario(path.string()), Error);
  EXPECT_THROW((void)loadScenario(path.string()), std::invalid_argument);
  EXPECT_THROW((void)loadScenario(scratch("missing.json").string()), InputError);
}

TEST(ApiErrors, ParsedTextRoundTrips) {
  const Scenario s = test::scenario("paper-08wp.json");
  const Scenario again = parseScenario(s.toJson(), std::string(PDM_SOURCE_DIR) + "/scenarios");
  EXPECT_EQ(again.toJson(), s.toJson());
  EXPECT_EQ(again.name(), s.name());
  EXPECT_EQ(again.waypoints().size(), s.waypoints().size());
}

TEST(ApiErrors, SavingWhereNoDirectoryIsAFileErrorNamingThePath) {
  const Scenario s = test::scenario("paper-07wp.json");
  const std::string path = (scratch("x") / "no" / "such.json").string();
  try {
    s.save(path);
    FAIL() << "saved";
  } catch (const FileError& e) {
    EXPECT_EQ(e.where(), path);
    EXPECT_NE(std::string(e.what()).find("cannot create"), std::string::npos) << e.what();
  }
  const std::string good = scratch("good.json").string();
  s.save(good);
  EXPECT_EQ(loadScenario(good).toJson(), s.toJson());
}

TEST(ApiErrors, ConfigurationErrorsAreInvalidArgumentsAndErrors) {
  PlanRequest request;
  request.scenario = test::scenario("paper-07wp.json");
  request.planner = "nosuch";
  EXPECT_THROW((void)plan(request), std::invalid_argument);
  EXPECT_THROW((void)plan(request), Error);
  try {
    (void)plan(request);
  } catch (const std::exception& e) {  // exactly one std::exception base: this catch is not ambiguous
    EXPECT_NE(std::string(e.what()).find("unknown planner 'nosuch'"), std::string::npos) << e.what();
  }
}

TEST(ApiErrors, AColumnThatIsNotThereIsNamed) {
  Table t{{"t_s"}, {{0.0, 1.0}}};
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("t_s")[1], 1.0);
  try {
    (void)t.column("soc");
    FAIL();
  } catch (const ConfigurationError& e) {
    EXPECT_EQ(e.where(), "soc");
  }
}

TEST(ApiVersion, IsTheSecondWordOfPdmVersion) {
  const std::string cmd = std::string("\"") + PDM_BINARY + "\" --version";
  std::string out;
  if (FILE* pipe = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
    ::pclose(pipe);
  }
  EXPECT_EQ(out.rfind(std::string("pdm ") + version(), 0), 0u) << out;
}

}  // namespace
}  // namespace pdm::api
