// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of `pdm battery fit`, `pdm battery aging` and the pack in `simulate --json`
// (docs/battery.md).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_temp_dir.h"
#include "run_pdm.h"

namespace pdm::test {
namespace {

const std::string kFitData = std::string(PDM_TEST_DATA_DIR) + "/battery";
const std::string kCycle1 = "\"" + kFitData + "/b0005_cycle1.csv\"";
const std::string kCycle2 = "\"" + kFitData + "/b0005_cycle2.csv\"";

std::vector<std::string> keys(const nlohmann::json& j) {
  std::vector<std::string> out;
  for (const auto& [k, v] : j.items()) out.push_back(k);
  return out;
}

TEST(BatteryFitCli, FitsTheNasaCycleWritesTheCellAndTheJsonContract) {
  CliTempDir dir("fit");
  const PdmRun r = runPdm("battery fit " + kCycle1 + " -o " + dir.quoted("cell.json") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(keys(j),
            (std::vector<std::string>{"evaluations", "files", "params", "rmse_mv", "std_errors", "wall_s"}));
  EXPECT_EQ(keys(j["params"]), keys(j["std_errors"]));
  EXPECT_TRUE(j["params"].contains("qMax") && j["params"].contains("Rs"));
  EXPECT_LT(j["rmse_mv"].get<double>(), 5.0);
  ASSERT_EQ(j["files"].size(), 1u);
  EXPECT_EQ(keys(j["files"][0]), (std::vector<std::string>{"file", "rmse_mv", "rows", "t_end_s"}));
  EXPECT_EQ(j["files"][0]["rows"], 173);
  EXPECT_GT(j["evaluations"].get<long>(), 10);
  EXPECT_NE(r.err.find("sign was flipped"), std::string::npos) << r.err;
  // The cell file is a plain object of names `pdm battery --params` takes.
  const nlohmann::json cell = nlohmann::json::parse(readWholeFile(dir / "cell.json"));
  EXPECT_EQ(cell["qMax"], j["params"]["qMax"]);
  EXPECT_TRUE(cell.contains("initial_soc"));
  const PdmRun csv = runPdm("battery --params " + dir.quoted("cell.json") + " --current 2.01 --dt 10 --csv");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out.substr(0, 17), "t_s,voltage_v,soc");
}

TEST(BatteryFitCli, TheCellReplaysTheFittedCurveThroughTheMeasuredProfile) {
  CliTempDir dir("replay");
  ASSERT_EQ(runPdm("battery fit " + kCycle1 + " -o " + dir.quoted("cell.json") + " --residuals " +
                   dir.quoted("res.csv"))
                .exit_code,
            0);
  const PdmRun replay =
      runPdm("battery --params " + dir.quoted("cell.json") + " --profile " + kCycle1 + " --csv");
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  // Every fitted row of --residuals appears in the replay with the same model voltage.
  std::map<double, double> replayed;
  std::istringstream in(replay.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,voltage_v,measured_v");
  while (std::getline(in, line)) {
    double t, v, m;
    char c1, c2;
    std::istringstream(line) >> t >> c1 >> v >> c2 >> m;
    replayed[t] = v;
  }
  std::istringstream res(readWholeFile(dir / "res.csv"));
  std::getline(res, line);
  EXPECT_EQ(line, "file,t_s,measured_v,fitted_v,residual_mv");
  int rows = 0;
  while (std::getline(res, line)) {
    std::istringstream cells(line.substr(line.find(',') + 1));
    double t, measured, fitted;
    char c;
    cells >> t >> c >> measured >> c >> fitted;
    const auto it = replayed.lower_bound(t - 1e-6);
    ASSERT_NE(it, replayed.end());
    EXPECT_NEAR(it->second, fitted, 1e-6) << t;
    ++rows;
  }
  EXPECT_EQ(rows, 173);
  const PdmRun summary = runPdm("battery --params " + dir.quoted("cell.json") + " --profile " + kCycle2);
  EXPECT_EQ(summary.exit_code, 0);
  EXPECT_NE(summary.out.find("RMSE"), std::string::npos);
}

TEST(BatteryFitCli, FitsFilesJointlyAndTakesAStartAndNames) {
  CliTempDir dir("joint");
  std::ofstream(dir / "start.json") << R"({"Rs": 0.04})";
  const PdmRun r = runPdm("battery fit " + kCycle1 + " " + kCycle2 + " -o " + dir.quoted("cell.json") +
                          " --params " + dir.quoted("start.json") + " --fit qMax,CMax,Rs,Rcp0 --json");
  ASSERT_LE(r.exit_code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["files"].size(), 2u);
  EXPECT_EQ(keys(j["params"]), (std::vector<std::string>{"CMax", "Rcp0", "Rs", "qMax"}));
}

TEST(BatteryFitCli, BadDataExitsTwoNamingTheFileRowAndColumn) {
  CliTempDir dir("bad");
  const std::string ok =
      "time_s,current_a,voltage_v\n0,0,4.19\n10,2,3.98\n20,2,3.95\n30,2,3.93\n40,2,3.91\n50,2,3.89\n";
  auto expect = [&](const std::string& name, const std::string& text, std::vector<std::string> parts) {
    std::ofstream(dir / name) << text;
    const PdmRun r = runPdm("battery fit " + dir.quoted(name) + " -o " + dir.quoted("cell.json"));
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_EQ(r.out, "") << name;
    parts.push_back(name);
    for (const auto& p : parts)
      EXPECT_NE(r.err.find(p), std::string::npos) << name << ": \"" << p << "\" in " << r.err;
  };
  std::string nan = ok;
  nan.replace(nan.find("3.93"), 4, "NaN");
  expect("nan.csv", nan, {"row 4 (line 5)", "column \"voltage_v\""});
  std::string back = ok;
  back.replace(back.find("\n30,"), 4, "\n15,");
  expect("back.csv", back, {"row 4", "column \"time_s\"", "time must increase"});
  expect("nocurrent.csv", "time_s,voltage_v\n0,4\n1,4\n2,4\n3,4\n4,4\n", {"no current column"});
  expect("rest.csv", "time_s,current_a,voltage_v\n0,0,4\n1,0,4\n2,0,4\n3,0,4\n4,0,4\n", {"no discharge"});
  expect("short.csv", "time_s,current_a,voltage_v\n0,2,4\n1,2,3.9\n", {"too few rows"});
  expect("text.csv", "time_s,current_a,voltage_v\n0,2,4\n1,two,3.9\n2,2,3.8\n3,2,3.7\n4,2,3.6\n",
         {"row 2", "column \"current_a\"", "not a number"});
  const PdmRun missing = runPdm("battery fit /nonexistent/x.csv -o " + dir.quoted("c.json"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/x.csv"), std::string::npos);
  const PdmRun name = runPdm("battery fit " + kCycle1 + " -o " + dir.quoted("c.json") + " --fit qMax,Jt");
  EXPECT_EQ(name.exit_code, 2);
  EXPECT_NE(name.err.find("Jt"), std::string::npos);
  EXPECT_EQ(runPdm("battery fit " + kCycle1).exit_code, 2);  // -o is required
}

TEST(BatteryAgingCli, ForecastsTheNasaHistoryWithTheJsonContract) {
  CliTempDir dir("aging");
  const PdmRun r =
      runPdm("battery aging \"" + kFitData + "/b0005_capacity.csv\" --train 60 --eol 1.4 --samples 500 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(keys(j),
            (std::vector<std::string>{"eol_ah", "eol_cycle", "model", "predicted", "rul_cycles", "train"}));
  EXPECT_EQ(j["train"], 60);
  EXPECT_EQ(j["eol_ah"], 1.4);
  EXPECT_EQ(keys(j["eol_cycle"]), (std::vector<std::string>{"p5", "p50", "p95"}));
  ASSERT_TRUE(j["eol_cycle"]["p50"].is_number_integer());
  EXPECT_EQ(j["rul_cycles"]["p50"].get<int>(), j["eol_cycle"]["p50"].get<int>() - 60);
  ASSERT_EQ(j["predicted"].size(), 3u * 168 - 60);
  EXPECT_EQ(j["predicted"][0]["cycle"], 61);
  EXPECT_EQ(keys(j["predicted"][0]), (std::vector<std::string>{"cycle", "p5", "p50", "p95"}));
  // Deterministic for a seed.
  EXPECT_EQ(
      runPdm("battery aging \"" + kFitData + "/b0005_capacity.csv\" --train 60 --eol 1.4 --samples 500 --json")
          .out,
      r.out);
  // A threshold it never reaches within a short horizon: null, not a number.
  const PdmRun never =
      runPdm("battery aging \"" + kFitData +
             "/b0005_capacity.csv\" --train 60 --eol 0.2 --horizon 200 --samples 200 --json");
  ASSERT_EQ(never.exit_code, 0) << never.err;
  const nlohmann::json n = nlohmann::json::parse(never.out);
  EXPECT_TRUE(n["eol_cycle"]["p50"].is_null());
  EXPECT_TRUE(n["rul_cycles"]["p95"].is_null());
}

TEST(BatteryAgingCli, BadInputExitsTwo) {
  CliTempDir dir("aging_bad");
  std::ofstream(dir / "h.csv") << "cycle,capacity\n1,2\n1,1.9\n";
  const PdmRun r = runPdm("battery aging " + dir.quoted("h.csv") + " --train 2 --eol 1.4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("row 2"), std::string::npos) << r.err;
  const std::string h = "\"" + kFitData + "/b0005_capacity.csv\"";
  EXPECT_EQ(runPdm("battery aging " + h + " --train 500 --eol 1.4").exit_code, 2);
  EXPECT_EQ(runPdm("battery aging " + h + " --train 60 --eol -1").exit_code, 2);
  EXPECT_EQ(runPdm("battery aging " + h + " --eol 1.4").exit_code, 2);  // --train is required
}

TEST(BatteryCli, CurrentStillWorksBesideTheSubcommands) {
  const PdmRun r = runPdm("battery --current 4 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["eod_s"].get<double>(), 1830.8, 1.0);
  const PdmRun none = runPdm("battery");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("--current"), std::string::npos);
  EXPECT_EQ(runPdm("battery --current 2 --profile " + kCycle1).exit_code, 2);
}

TEST(BenchBatteryCli, RunsOnAFolderLaidOutLikeThePcoeRecords) {
  CliTempDir dir("bench_battery");
  std::filesystem::create_directories(dir / "data/CELLX");
  std::filesystem::copy_file(kFitData + "/b0005_cycle1.csv", dir / "data/CELLX/dis_1_cap_1.856.csv");
  std::filesystem::copy_file(kFitData + "/b0005_cycle2.csv", dir / "data/CELLX/dis_2_cap_1.846.csv");
  std::filesystem::copy_file(kFitData + "/b0005_capacity.csv", dir / "data/CELLX_discharge.csv");
  const PdmRun r = runPdm("bench battery --data " + dir.quoted("data") + " --out " + dir.quoted("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = readWholeFile(dir / "out/battery_tables.md");
  EXPECT_NE(md.find("| CELLX | 2 | fit of cycle 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| CELLX | 2 | bundled |"), std::string::npos) << md;
  for (const char* n : {"| CELLX | 40 |", "| CELLX | 60 |", "| CELLX | 80 |"})
    EXPECT_NE(md.find(n), std::string::npos) << n;
  EXPECT_NE(md.find("| CELLX | 1 | 173 |"), std::string::npos) << md;  // the fit of cycle 1 and its rows
  EXPECT_NE(readWholeFile(dir / "out/battery_tables.csv").find("aging,CELLX,60,"), std::string::npos);
#ifdef PDM_HAVE_FIGURES
  for (const char* png :
       {"CELLX_cycle1_fit.png", "CELLX_fade_40.png", "CELLX_fade_60.png", "CELLX_fade_80.png"})
    EXPECT_GT(std::filesystem::file_size(dir / ("out/" + std::string(png))), 5000u) << png;
#endif
  std::filesystem::create_directories(dir / "empty");
  EXPECT_EQ(runPdm("bench battery --data " + dir.quoted("empty") + " --out " + dir.quoted("o")).exit_code, 2);
  const PdmRun missing = runPdm("bench battery --data /nonexistent/cells --out " + dir.quoted("o"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/cells"), std::string::npos);
}

TEST(SimulateCli, ReportsThePackFlownWithItsHealth) {
  CliTempDir dir("health");
  nlohmann::json s =
      nlohmann::json::parse(readWholeFile(std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp.json"));
  const PdmRun plain =
      runPdm("simulate \"" + std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp.json\" --json");
  const nlohmann::json p = nlohmann::json::parse(plain.out);
  EXPECT_EQ(p["battery"]["cell"], "bundled");
  EXPECT_DOUBLE_EQ(p["battery"]["capacity_ah"].get<double>(), 12.0);
  EXPECT_EQ(p["battery"]["capacity_fraction"], 1.0);
  s["battery_health"] = {{"capacity_fraction", 0.8}, {"resistance_factor", 1.5}};
  std::ofstream(dir / "aged.json") << s.dump(2);
  const PdmRun aged = runPdm("simulate " + dir.quoted("aged.json") + " --json");
  const nlohmann::json a = nlohmann::json::parse(aged.out);
  EXPECT_NEAR(a["battery"]["capacity_ah"].get<double>(), 0.8 * 12.0, 1e-9);
  EXPECT_EQ(a["battery"]["capacity_fraction"], 0.8);
  EXPECT_EQ(a["battery"]["resistance_factor"], 1.5);
  EXPECT_LT(a["soc_end"].get<double>(), p["soc_end"].get<double>());
}

}  // namespace
}  // namespace pdm::test
