// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of `pdm simulate` (docs/formats.md#command-line).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "planning/planner_registry.h"
#include "run_pdm.h"

namespace pdm::test {
namespace {

const std::string kSimulatePaper10 = std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp.json";

}  // namespace

TEST(SimulateCli, InitialRouteWithFaultFailsWithJsonReport) {
  const PdmRun r = runPdm("simulate \"" + kSimulatePaper10 + "\" --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);   // exactly one JSON object
  EXPECT_EQ(j["status"], "failed");
  ASSERT_TRUE(j["failure"].is_object());
  const std::string reason = j["failure"]["reason"];
  EXPECT_TRUE(reason == "motor_temperature" || reason == "end_of_discharge" || reason == "thrust") << reason;
  EXPECT_GT(j["failure"]["t_s"].get<double>(), 0.0);
  for (const char* key : {"reward", "visited", "duration_s", "max_motor_temp_c", "soc_end", "energy_index_end",
                          "health_index_end", "events"})
    EXPECT_TRUE(j.contains(key)) << key;
  bool saw_fault = false, saw_failure = false;
  double last_t = -1.0;
  for (const auto& e : j["events"]) {
    EXPECT_GE(e["t_s"].get<double>(), last_t);   // in time order
    last_t = e["t_s"].get<double>();
    saw_fault = saw_fault || e["type"] == "fault_onset";
    saw_failure = saw_failure || e["type"] == "failure";
  }
  EXPECT_TRUE(saw_fault);
  EXPECT_TRUE(saw_failure);
}

TEST(SimulateCli, RouteAfterFaultCountsTheWholeMission) {
  const PdmRun r = runPdm("simulate \"" + kSimulatePaper10 + "\" --route 1 --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_TRUE(j["failure"].is_null());
  EXPECT_DOUBLE_EQ(j["reward"].get<double>(), 41.0 + 52.0);
  EXPECT_EQ(j["visited"], (nlohmann::json{1, 2}));
}

TEST(SimulateCli, CsvHasTheContractColumnsAndOneRowPerSample) {
  const auto csv = std::filesystem::temp_directory_path() / "pdm_simulate_cli_test.csv";
  const PdmRun r = runPdm("simulate \"" + kSimulatePaper10 + "\" --route 4,1 --csv \"" + csv.string() + "\"");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(readWholeFile(csv));
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t_s,x_m,y_m,z_m,airspeed_mps,heading_deg,gamma_deg,bank_deg,lift_n,drag_n,thrust_n,"
                         "current_a,voltage_v,soc,battery_temp_c,motor1_temp_c,motor2_temp_c,energy_index,"
                         "health_index,segment",
                         0),
            0u);
  int rows = 0;
  double last_t = -1.0;
  while (std::getline(in, line)) {
    ++rows;
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_GT(t, last_t);
    last_t = t;
  }
  EXPECT_GT(rows, 50);
  std::filesystem::remove(csv);
}

TEST(SimulateCli, BadInputExitsTwoWithAMessage) {
  EXPECT_EQ(runPdm("simulate /nonexistent/file.json").exit_code, 2);
  PdmRun r = runPdm("simulate \"" + kSimulatePaper10 + "\" --route 4,5,8");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("must end at home"), std::string::npos) << r.err;
  r = runPdm("simulate \"" + kSimulatePaper10 + "\" --route 4,99,1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("99"), std::string::npos) << r.err;
  r = runPdm("simulate \"" + kSimulatePaper10 + "\" --route 4,x,1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(runPdm("simulate \"" + kSimulatePaper10 + "\" --no-such-flag").exit_code, 2);
  EXPECT_EQ(runPdm("simulate \"" + kSimulatePaper10 + "\" --route 1 --initial").exit_code, 2);
  EXPECT_EQ(runPdm("simulate --help").exit_code, 0);
}

TEST(PlanCli, BacktrackingFindsAFeasibleRouteWithTheContractKeys) {
  const PdmRun r = runPdm("plan \"" + std::string(PDM_SOURCE_DIR) + "/scenarios/paper-07wp.json\" --planner bt --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"planner", "status", "route", "reward", "visited", "calls", "calls_unique", "legs",
                          "legs_uncached", "wall_s", "energy_index_end", "health_index_end"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["planner"], "bt");
  EXPECT_EQ(j["route"].back(), 1);
  EXPECT_GE(j["legs_uncached"].get<long>(), j["legs"].get<long>());
  EXPECT_GE(j["calls"].get<long>(), j["calls_unique"].get<long>());
}

TEST(PlanCli, ListPlannersPrintsTheRegistryOnePerLine) {
  const auto r = runPdm("plan --list-planners");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string expected;
  for (const std::string& name : makePlannerRegistry().names()) expected += name + "\n";
  EXPECT_EQ(r.out, expected);
  EXPECT_EQ(runPdm("plan").exit_code, 2);  // a scenario is still required to plan
}

TEST(PlanCli, BadPlannerOrParameterExitsTwo) {
  const std::string s = "\"" + std::string(PDM_SOURCE_DIR) + "/scenarios/paper-07wp.json\"";
  PdmRun r = runPdm("plan " + s + " --planner nosuch");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown planner"), std::string::npos) << r.err;
  r = runPdm("plan " + s + " --planner bt --param depth=3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("depth"), std::string::npos) << r.err;
  r = runPdm("plan " + s + " --planner bt --param junk");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(runPdm("plan " + s + " --max-calls -5").exit_code, 2);
}

TEST(PlanCli, CallBudgetStopsTheSearchWithTheBestSoFar) {
  const PdmRun r = runPdm("plan \"" + kSimulatePaper10 + "\" --planner bt --max-calls 40 --json");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "stopped");
  EXPECT_LE(j["calls"].get<long>(), 40);
  EXPECT_EQ(r.exit_code, j["route"].empty() ? 1 : 0);
}

}  // namespace pdm::test
