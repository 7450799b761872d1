// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of what `pdm simulate` says about the operator's view (docs/formats.md#command-line): the
// point of no return in --json, and the leg table of --legs whose energies add up to the route's.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "cli_temp_dir.h"
#include "run_pdm.h"

namespace pdm::test {
namespace {

const std::string kLegsPaper10 = std::string(PDM_SOURCE_DIR) + "/scenarios/paper-10wp.json";

std::vector<std::vector<std::string>> csvRows(const std::string& text, std::string* header) {
  std::istringstream in(text);
  std::getline(in, *header);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream fields(line);
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST(SimulateLegsCli, TheInitialRoutesPointOfNoReturnComesBeforeItsFailure) {
  const PdmRun r = runPdm("simulate \"" + kLegsPaper10 + "\" --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["point_of_no_return"].is_object()) << j.dump();
  const auto& p = j["point_of_no_return"];
  EXPECT_EQ(p.size(), 3u);
  for (const char* key : {"t_s", "x_m", "y_m"}) EXPECT_TRUE(p[key].is_number()) << key;
  EXPECT_LE(p["t_s"].get<double>(), j["failure"]["t_s"].get<double>());
  double fault_t = -1.0;
  for (const auto& e : j["events"])
    if (e["type"] == "fault_onset") fault_t = e["t_s"];
  EXPECT_GE(p["t_s"].get<double>(), fault_t);
}

TEST(SimulateLegsCli, AFeasibleRouteCanAlwaysTurnHomeAndItsLegsAddUp) {
  CliTempDir dir("simulate_legs");
  const PdmRun r =
      runPdm("simulate \"" + kLegsPaper10 + "\" --route 4,8,9,7,1 --json --legs " + dir.quoted("legs.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::string header;
  const auto rows = csvRows(readWholeFile(dir / "legs.csv"), &header);
  EXPECT_EQ(header, "from,to,duration_s,energy_wh,soc_arrival,motor_temp_arrival_c,margin");
  ASSERT_EQ(rows.size(), 5u);
  const std::vector<std::string> to = {"4", "8", "9", "7", "1"};
  double energy_wh = 0.0, margin = 1.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 7u);
    EXPECT_EQ(rows[i][0], i == 0 ? "" : to[i - 1]) << "the first leg leaves the fault point";
    EXPECT_EQ(rows[i][1], to[i]);
    energy_wh += std::stod(rows[i][3]);
    margin = std::min(margin, std::stod(rows[i][6]));
  }
  EXPECT_NEAR(energy_wh, j["energy_wh"].get<double>(), 1e-9 * energy_wh);
  EXPECT_DOUBLE_EQ(margin, j["margin"].get<double>());
  EXPECT_DOUBLE_EQ(std::stod(rows.back()[4]), j["soc_end"].get<double>());
  EXPECT_EQ(j["point_of_no_return"], (nlohmann::json{{"always", true}})) << j["point_of_no_return"].dump();
}

TEST(SimulateLegsCli, TheFailingLegHasNoArrival) {
  CliTempDir dir("simulate_legs_fail");
  const PdmRun r = runPdm("simulate \"" + kLegsPaper10 + "\" --legs " + dir.quoted("legs.csv"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  std::string header;
  const auto rows = csvRows(readWholeFile(dir / "legs.csv"), &header);
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(rows.front()[0], "1") << "the initial route from take-off";
  EXPECT_EQ(rows.back()[4], "");
  EXPECT_EQ(rows.back()[5], "");
  EXPECT_NE(rows[rows.size() - 2][4], "");
  const PdmRun text = runPdm("simulate \"" + kLegsPaper10 + "\"");
  EXPECT_NE(text.out.find("point of no return: t = "), std::string::npos) << text.out;
}

TEST(SimulateLegsCli, AnUnwritableLegsFileIsBadInput) {
  const PdmRun r = runPdm("simulate \"" + kLegsPaper10 + "\" --legs /nonexistent-dir/legs.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--legs"), std::string::npos) << r.err;
}

}  // namespace pdm::test
